#include "app/gui/thermal/thermal_panel.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "kernel/field.h"

namespace leme::gui::thermal {

namespace {

constexpr int kMargin = 8;
constexpr int kRowHeight = 44;
constexpr int kLabelWidth = 150;
constexpr int kScaleHeight = 14;

bool endsWith(const std::string& text, const char* suffix) {
    const std::string s(suffix);
    return text.size() >= s.size() && text.compare(text.size() - s.size(), s.size(), s) == 0;
}

// Cold blue to hot red through green and yellow, for u in [0, 1].
QColor falseColour(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return QColor::fromHsvF(float((1.0 - u) * 240.0 / 360.0), 0.85f, 0.95f);
}

}  // namespace

ThermalPanel::ThermalPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("ThermalPanel"));
    setMinimumHeight(120);
    setMinimumWidth(kLabelWidth + 300);  // a strip narrower than this cannot show its scale
    setToolTip(tr("Click a node of a strip to plot its temperature"));
}

void ThermalPanel::setFrameLayout(const views::FrameLayout* layout) {
    layout_ = layout;
    networks_.clear();
    heaters_.clear();
    haveFrame_ = false;
    if (layout_) {
        for (std::size_t i = 0; i < layout_->fieldCount(); ++i) {
            const Field& f = layout_->field(i);
            if (endsWith(f.path(), ".Thermal_Y_Temperature")) {
                networks_.push_back({QString::fromStdString(f.path()), i, {}});
            } else if (endsWith(f.path(), ".Heater_Y_On") && f.count() == 1) {
                heaters_.push_back({QString::fromStdString(f.path()), i, false});
            }
        }
    }
    update();
}

void ThermalPanel::showFrame(const views::SimulationFrame& frame) {
    if (!layout_ || !layout_->holds(frame)) return;
    for (Network& n : networks_) {
        const std::size_t count = layout_->field(n.field).count();
        n.kelvin.resize(count);
        for (std::size_t e = 0; e < count; ++e) {
            n.kelvin[e] = layout_->elementAsDouble(frame, n.field, e);
        }
    }
    for (Heater& h : heaters_) h.on = layout_->elementAsDouble(frame, h.field, 0) != 0.0;
    haveFrame_ = true;
    if (isVisible()) update();
}

QRect ThermalPanel::stripRect(std::size_t row) const {
    const int top = kMargin + int(row) * (kRowHeight + kScaleHeight + kMargin);
    return {kLabelWidth, top, std::max(40, width() - kLabelWidth - kMargin), kRowHeight};
}

QString ThermalPanel::nodeAt(const QPoint& point) const {
    for (std::size_t row = 0; row < networks_.size(); ++row) {
        const Network& n = networks_[row];
        const QRect r = stripRect(row);
        if (n.kelvin.size() < 2 || !r.contains(point)) continue;
        const auto k = std::min(
            n.kelvin.size() - 1,
            std::size_t(double(point.x() - r.left()) / r.width() * double(n.kelvin.size())));
        return QStringLiteral("%1[%2]").arg(n.path).arg(k);
    }
    return {};
}

void ThermalPanel::mousePressEvent(QMouseEvent* event) {
    const QString node = nodeAt(event->position().toPoint());
    if (!node.isEmpty()) Q_EMIT plotRequested(node);
}

void ThermalPanel::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    if (networks_.empty()) {
        p.drawText(rect(), Qt::AlignCenter, tr("This scenario has no thermal network."));
        return;
    }
    const QFontMetrics metrics(font());
    for (std::size_t row = 0; row < networks_.size(); ++row) {
        const Network& n = networks_[row];
        const QRect r = stripRect(row);
        const QString name = n.path.section(QLatin1Char('.'), 0, 0);
        p.setPen(palette().windowText().color());
        p.drawText(QRect(kMargin, r.top(), kLabelWidth - 2 * kMargin, r.height()),
                   Qt::AlignLeft | Qt::AlignVCenter, name);
        if (!haveFrame_ || n.kelvin.empty()) continue;
        if (n.kelvin.size() == 1) {
            // A one-node body: a disc in the colour of its temperature, and the number.
            const QRect disc(r.left(), r.top(), r.height(), r.height());
            // On a fixed 200-400 K scale: one node has no spread to scale to.
            p.setBrush(falseColour((n.kelvin[0] - 200.0) / 200.0));
            p.setPen(Qt::NoPen);
            p.drawEllipse(disc);
            p.setPen(palette().windowText().color());
            p.drawText(QRect(disc.right() + kMargin, r.top(), r.width() - r.height(), r.height()),
                       Qt::AlignLeft | Qt::AlignVCenter,
                       tr("%1 K (%2 °C)")
                           .arg(n.kelvin[0], 0, 'f', 2)
                           .arg(n.kelvin[0] - 273.15, 0, 'f', 2));
            continue;
        }
        const auto [lo, hi] = std::minmax_element(n.kelvin.begin(), n.kelvin.end());
        // A scale that always spans at least 1 K, so a uniform body is not all one extreme.
        const double low = std::min(*lo, *hi - 1.0);
        const double span = std::max(*hi - low, 1.0);
        const double w = double(r.width()) / double(n.kelvin.size());
        for (std::size_t k = 0; k < n.kelvin.size(); ++k) {
            const QRectF cell(r.left() + double(k) * w, r.top(), w + 0.5, r.height());
            p.fillRect(cell, falseColour((n.kelvin[k] - low) / span));
        }
        p.setPen(palette().mid().color());
        p.setBrush(Qt::NoBrush);
        p.drawRect(r);
        // The colour scale under the strip, with its ends in kelvin.
        const QRect scale(r.left(), r.bottom() + 2, r.width(), kScaleHeight - 2);
        QLinearGradient gradient(scale.topLeft(), scale.topRight());
        for (int i = 0; i <= 8; ++i) gradient.setColorAt(i / 8.0, falseColour(i / 8.0));
        p.fillRect(scale.adjusted(metrics.horizontalAdvance(QStringLiteral("0000.0 K ")), 0,
                                  -metrics.horizontalAdvance(QStringLiteral("0000.0 K ")), 0),
                   gradient);
        p.setPen(palette().windowText().color());
        p.drawText(scale, Qt::AlignLeft | Qt::AlignVCenter, tr("%1 K").arg(low, 0, 'f', 1));
        p.drawText(scale, Qt::AlignRight | Qt::AlignVCenter, tr("%1 K").arg(low + span, 0, 'f', 1));
    }
    // Heaters, on one line at the bottom.
    int x = kMargin;
    const int y = height() - kMargin - metrics.height();
    for (const Heater& h : heaters_) {
        const QString text =
            tr("%1: %2").arg(h.path.section(QLatin1Char('.'), 0, 0), h.on ? tr("on") : tr("off"));
        p.setBrush(h.on ? QColor(230, 80, 30) : palette().mid().color());
        p.setPen(Qt::NoPen);
        p.drawEllipse(QRect(x, y + 2, metrics.height() - 4, metrics.height() - 4));
        p.setPen(palette().windowText().color());
        p.drawText(x + metrics.height(), y + metrics.ascent(), text);
        x += metrics.height() + metrics.horizontalAdvance(text) + 2 * kMargin;
    }
}

}  // namespace leme::gui::thermal
