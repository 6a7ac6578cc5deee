#pragma once
// An item delegate that lays out each cell's text once and draws it from then on as a
// QStaticText, for views whose texts mostly repeat from one paint to the next (the model tree:
// names, units and kinds, and the values of parameters).
// Qt's own delegate shapes a cell's text three times at every paint (its size, its elision,
// its drawing): that was 90% of a whole repaint of the model tree (bench/bench_model_tree.cpp).

#include <QHash>
#include <QStaticText>
#include <QStyledItemDelegate>

namespace leme::views {

class CachedTextDelegate : public QStyledItemDelegate {
  public:
    using QStyledItemDelegate::QStyledItemDelegate;

    void paint(QPainter* painter, const QStyleOptionViewItem& option,
               const QModelIndex& index) const override;

  private:
    struct Key {
        QString text;
        QFont font;
        int width;
        Qt::TextElideMode elide;
        bool operator==(const Key& other) const {
            return width == other.width && elide == other.elide && text == other.text &&
                   font == other.font;
        }
    };
    friend size_t qHash(const Key& key, size_t seed) {
        return qHashMulti(seed, key.text, key.font, key.width, int(key.elide));
    }

    const QStaticText& laidOut(const Key& key) const;

    // Bounded: a column of values that do change would otherwise grow it without end.
    static constexpr qsizetype kMaxCached = 4096;
    mutable QHash<Key, QStaticText> cache_;
};

}  // namespace leme::views
