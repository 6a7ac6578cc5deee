#include "views/cached_text_delegate.h"

#include <QApplication>
#include <QPainter>

namespace leme::views {

const QStaticText& CachedTextDelegate::laidOut(const Key& key) const {
    if (auto found = cache_.constFind(key); found != cache_.constEnd()) return *found;
    if (cache_.size() >= kMaxCached) cache_.clear();
    QStaticText laid(QFontMetrics(key.font).elidedText(key.text, key.elide, key.width));
    laid.setTextFormat(Qt::PlainText);
    laid.prepare(QTransform(), key.font);
    return *cache_.insert(key, std::move(laid));
}

void CachedTextDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option,
                               const QModelIndex& index) const {
    QStyleOptionViewItem opt = option;
    initStyleOption(&opt, index);
    const QString text = opt.text;
    opt.text.clear();  // the style draws the background, selection and focus; the text is ours
    const QWidget* widget = opt.widget;
    QStyle* style = widget ? widget->style() : QApplication::style();
    style->drawControl(QStyle::CE_ItemViewItem, &opt, painter, widget);
    if (text.isEmpty()) return;

    // Where and in which colour the style would draw it (QCommonStyle's CE_ItemViewItem).
    const int margin = style->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, widget) + 1;
    const QRect rect = opt.rect.adjusted(margin, 0, -margin, 0);
    QPalette::ColorGroup group =
        opt.state & QStyle::State_Enabled ? QPalette::Normal : QPalette::Disabled;
    if (group == QPalette::Normal && !(opt.state & QStyle::State_Active))
        group = QPalette::Inactive;
    const QStaticText& laid = laidOut({text, opt.font, rect.width(), opt.textElideMode});
    painter->save();
    painter->setFont(opt.font);
    painter->setPen(opt.palette.color(
        group, opt.state & QStyle::State_Selected ? QPalette::HighlightedText : QPalette::Text));
    const qreal top = rect.top() + (rect.height() - laid.size().height()) / 2.0;
    painter->drawStaticText(QPointF(rect.left(), top), laid);
    painter->restore();
}

}  // namespace leme::views
