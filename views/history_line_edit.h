#pragma once
// A line edit that remembers what was entered: Up and Down walk through earlier lines, as in a
// shell. A popup completer, when open, keeps the arrow keys for itself. The oldest lines go
// beyond kMaxLines, so a long session's console does not grow for ever.

#include <QLineEdit>
#include <QStringList>

namespace leme::views {

class HistoryLineEdit : public QLineEdit {
    Q_OBJECT
  public:
    // As many as a shell keeps (bash's HISTSIZE is 500); more than a day's typing.
    static constexpr qsizetype kMaxLines = 1000;

    explicit HistoryLineEdit(QWidget* parent = nullptr);

    void remember(const QString& line);
    const QStringList& history() const { return history_; }

  protected:
    void keyPressEvent(QKeyEvent* event) override;

  private:
    QStringList history_;
    qsizetype position_ = 0;  // history_.size() means the line being typed
    QString draft_;
};

}  // namespace leme::views
