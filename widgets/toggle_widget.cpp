#include "toggle_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>

namespace leme::widgets {

namespace {
constexpr int kTrackWidth = 46;
constexpr int kTrackHeight = 24;
}  // namespace

ToggleWidget::ToggleWidget(QWidget* parent)
    : QWidget(parent), onText_(tr("On")), offText_(tr("Off")) {
    // paintEvent fills the whole widget first: what lies behind it need not be painted.
    setAttribute(Qt::WA_OpaquePaintEvent);
    setFocusPolicy(Qt::StrongFocus);
    setCursor(Qt::PointingHandCursor);
    connect(this, &ToggleWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

void ToggleWidget::setSteeringValue(const QList<double>& value) {
    if (value.size() == 1) setValue(value.front() != 0.0);
}

QList<ValueSignature> ToggleWidget::acceptedValues() { return {{ValueKind::Bool, 1, {}}}; }

void ToggleWidget::setStateTexts(const QString& onText, const QString& offText) {
    onText_ = onText;
    offText_ = offText;
    updateGeometry();
    update();
}

QSize ToggleWidget::sizeHint() const {
    const int textWidth = std::max(fontMetrics().horizontalAdvance(onText_),
                                   fontMetrics().horizontalAdvance(offText_));
    return {kTrackWidth + 16 + textWidth, kTrackHeight + 8};
}

void ToggleWidget::setValue(bool value) {
    value_ = value;
    update();
}

void ToggleWidget::toggleByUser() {
    value_ = !value_;
    update();
    Q_EMIT valueChanged(value_);
}

void ToggleWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().window());
    const QRectF track(4, 0.5 * (height() - kTrackHeight), kTrackWidth, kTrackHeight);
    painter.setPen(QPen(hasFocus() ? QColor(235, 130, 0) : QColor(90, 95, 110), 1.5));
    painter.setBrush(value_ ? QColor(60, 170, 80) : QColor(170, 172, 180));
    painter.drawRoundedRect(track, kTrackHeight / 2.0, kTrackHeight / 2.0);

    const double knobRadius = kTrackHeight / 2.0 - 3.0;
    const double knobX =
        value_ ? track.right() - kTrackHeight / 2.0 : track.left() + kTrackHeight / 2.0;
    painter.setPen(QPen(QColor(80, 80, 90), 1.0));
    painter.setBrush(QColor(250, 250, 252));
    painter.drawEllipse(QPointF(knobX, track.center().y()), knobRadius, knobRadius);

    painter.setPen(palette().windowText().color());
    painter.drawText(QRectF(track.right() + 8, 0, width() - track.right() - 8, height()),
                     Qt::AlignVCenter | Qt::AlignLeft, value_ ? onText_ : offText_);
}

void ToggleWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && rect().contains(event->position().toPoint()))
        toggleByUser();
}

namespace {
bool isFlipKey(const QKeyEvent& event) {
    return (event.modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier &&
           (event.key() == Qt::Key_Space || event.key() == Qt::Key_Return ||
            event.key() == Qt::Key_Enter);
}
}  // namespace

bool ToggleWidget::event(QEvent* event) {
    // Focused, the toggle takes Space and Enter even where a window uses them as shortcuts
    // (Leme's Run/Hold is Space).
    if (event->type() == QEvent::ShortcutOverride && isFlipKey(*static_cast<QKeyEvent*>(event))) {
        event->accept();
        return true;
    }
    return QWidget::event(event);
}

void ToggleWidget::keyPressEvent(QKeyEvent* event) {
    if (isFlipKey(*event)) {
        toggleByUser();
        return;
    }
    QWidget::keyPressEvent(event);
}

}  // namespace leme::widgets
