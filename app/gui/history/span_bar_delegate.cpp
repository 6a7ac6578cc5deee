#include "app/gui/history/span_bar_delegate.h"

#include <QPainter>
#include <algorithm>

namespace leme::gui {

void SpanBarDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option,
                            const QModelIndex& index) const {
    QStyledItemDelegate::paint(painter, option, QModelIndex());  // background and selection
    const double start = index.data(kStartRole).toDouble();
    const double end = index.data(kEndRole).toDouble();
    const double horizon = std::max(horizon_, 1e-9);
    const QRectF cell = QRectF(option.rect).adjusted(4, 3, -4, -3);
    const double left = cell.left() + cell.width() * std::clamp(start / horizon, 0.0, 1.0);
    const double right = cell.left() + cell.width() * std::clamp(end / horizon, 0.0, 1.0);
    const QRectF bar(left, cell.top(), std::max(2.0, right - left), cell.height());
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing);
    const bool current = index.data(kCurrentRole).toBool();
    const QColor fill = current ? QColor(0xe0, 0x7b, 0x20) : QColor(0x3a, 0x7b, 0xd5);
    painter->setPen(fill.darker(130));
    painter->setBrush(fill);
    painter->drawRoundedRect(bar, 2, 2);
    painter->restore();
}

}  // namespace leme::gui
