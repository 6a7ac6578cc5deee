#pragma once
// The model tree panel: a name filter over the tree, inline value editing (set), and a context
// menu to force, unforce, link or unlink an input, trigger, copy a path, plot a field or show
// its dependencies.

#include <QWidget>

#include "kernel/steering_command.h"

class QLineEdit;
class QSortFilterProxyModel;
class QTreeView;

namespace leme::views {

class ModelTreeModel;

class ModelTreePanel : public QWidget {
    Q_OBJECT
  public:
    explicit ModelTreePanel(ModelTreeModel* model, QWidget* parent = nullptr);

    QTreeView* view() const { return view_; }
    ModelTreeModel* model() const { return model_; }
    QLineEdit* filterEdit() const { return filter_; }
    // The tree model's index for a row of the view (through the filter).
    QModelIndex sourceIndex(const QModelIndex& viewIndex) const;
    QModelIndex viewIndexOfPath(const QString& path) const;

  Q_SIGNALS:
    void plotRequested(const QString& fieldPath);
    // The field's context menu: bind a widget to it, or hold the run on a rule about it.
    void bindRequested(const QString& fieldPath);
    void breakpointRequested(const QString& fieldPath, const QString& currentValue);

  private:
    void repaintValues(bool forcingChanged);
    void showContextMenu(const QPoint& position);
    void askAndSteer(const QModelIndex& source, SteeringAction action);
    void showDependencies(const QModelIndex& source);

    ModelTreeModel* model_;
    QSortFilterProxyModel* proxy_;
    QLineEdit* filter_;
    QTreeView* view_;
};

}  // namespace leme::views
