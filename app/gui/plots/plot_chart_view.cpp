#include "app/gui/plots/plot_chart_view.h"

#include <QMouseEvent>
#include <QValueAxis>
#include <QWheelEvent>
#include <cmath>

namespace leme::gui::plots {

namespace {
constexpr double kWheelZoomPerNotch = 1.25;

// Zooms one axis by `factor` (> 1 zooms in) keeping the value under `at` where it is.
void zoomAxis(QValueAxis* axis, double at, double factor) {
    const double low = at - (at - axis->min()) / factor;
    const double high = at + (axis->max() - at) / factor;
    if (high > low) axis->setRange(low, high);
}
}  // namespace

PlotChartView::PlotChartView(QChart* chart, QWidget* parent) : QChartView(chart, parent) {
    setRubberBand(QChartView::RectangleRubberBand);
    setRenderHint(QPainter::Antialiasing);
}

void PlotChartView::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0 || chart()->series().isEmpty()) return;
    const QPointF value = chart()->mapToValue(event->position(), chart()->series().first());
    const double factor = std::pow(kWheelZoomPerNotch, notches);
    const auto horizontal = chart()->axes(Qt::Horizontal);
    const auto vertical = chart()->axes(Qt::Vertical);
    if (event->modifiers() & Qt::ControlModifier) {
        if (auto* axis = vertical.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(vertical.first()))
            zoomAxis(axis, value.y(), factor);
    } else if (auto* axis =
                   horizontal.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(horizontal.first())) {
        zoomAxis(axis, value.x(), factor);
    }
    Q_EMIT userMoved();
    event->accept();
}

void PlotChartView::mousePressEvent(QMouseEvent* event) {
    const bool pan =
        event->button() == Qt::MiddleButton ||
        (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
    if (pan) {
        panning_ = true;
        lastPan_ = event->pos();
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton || event->button() == Qt::RightButton) Q_EMIT userMoved();
    QChartView::mousePressEvent(event);
}

void PlotChartView::mouseMoveEvent(QMouseEvent* event) {
    if (!panning_) {
        QChartView::mouseMoveEvent(event);
        return;
    }
    const QPoint delta = event->pos() - lastPan_;
    lastPan_ = event->pos();
    chart()->scroll(-delta.x(), delta.y());  // the data follows the hand
    Q_EMIT userMoved();
    event->accept();
}

void PlotChartView::mouseReleaseEvent(QMouseEvent* event) {
    if (panning_) {
        panning_ = false;
        event->accept();
        return;
    }
    QChartView::mouseReleaseEvent(event);
}

}  // namespace leme::gui::plots
