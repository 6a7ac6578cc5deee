#pragma once
// Draws a history node's span as a bar on the session's simulation horizon (thesis Fig 5.14):
// the cell is the whole horizon, 0 at the left, the latest end of any node at the right. The
// item carries start and end in seconds (kStartRole, kEndRole) and whether it is the current node.

#include <QStyledItemDelegate>

namespace leme::gui {

class SpanBarDelegate : public QStyledItemDelegate {
    Q_OBJECT
  public:
    static constexpr int kStartRole = Qt::UserRole + 1;
    static constexpr int kEndRole = Qt::UserRole + 2;
    static constexpr int kCurrentRole = Qt::UserRole + 3;

    using QStyledItemDelegate::QStyledItemDelegate;
    void setHorizon(double seconds) { horizon_ = seconds; }
    double horizon() const { return horizon_; }
    void paint(QPainter* painter, const QStyleOptionViewItem& option,
               const QModelIndex& index) const override;

  private:
    double horizon_ = 1.0;
};

}  // namespace leme::gui
