#include "views/history_line_edit.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QKeyEvent>

namespace leme::views {

HistoryLineEdit::HistoryLineEdit(QWidget* parent) : QLineEdit(parent) {}

void HistoryLineEdit::remember(const QString& line) {
    if (!line.isEmpty() && (history_.isEmpty() || history_.back() != line)) history_ << line;
    if (history_.size() > kMaxLines) history_.remove(0, history_.size() - kMaxLines);
    position_ = history_.size();
    draft_.clear();
}

void HistoryLineEdit::keyPressEvent(QKeyEvent* event) {
    const bool popupOpen = completer() && completer()->popup() && completer()->popup()->isVisible();
    if (!popupOpen && (event->key() == Qt::Key_Up || event->key() == Qt::Key_Down)) {
        if (position_ == history_.size()) draft_ = text();
        if (event->key() == Qt::Key_Up && position_ > 0) --position_;
        if (event->key() == Qt::Key_Down && position_ < history_.size()) ++position_;
        setText(position_ == history_.size() ? draft_ : history_[position_]);
        return;
    }
    QLineEdit::keyPressEvent(event);
}

}  // namespace leme::views
