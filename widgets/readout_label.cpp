#include "widgets/readout_label.h"

#include <QEvent>

namespace leme::widgets {

ReadoutLabel::ReadoutLabel(QWidget* parent) : QLabel(parent) {}

void ReadoutLabel::setReadout(const QString& text) {
    if (text == QLabel::text()) return;
    setText(text);
    fitText();
}

void ReadoutLabel::fitText() {
    // A size fixed in both directions is what stops Qt from laying out the parents again
    // (QWidget::updateGeometry does nothing for such a widget).
    const QSize wanted = sizeHint().expandedTo(fitted_);
    if (wanted == fitted_) return;
    fitted_ = wanted;
    setFixedSize(fitted_);
}

void ReadoutLabel::changeEvent(QEvent* event) {
    QLabel::changeEvent(event);
    // Another font or style: the sizes seen so far no longer say what fits.
    if (event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) {
        fitted_ = QSize();
        setMinimumSize(0, 0);
        setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
        fitText();
    }
}

}  // namespace leme::widgets
