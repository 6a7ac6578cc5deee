#include "views/model_tree_panel.h"

#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QSortFilterProxyModel>
#include <QTreeView>
#include <QVBoxLayout>

#include "views/cached_text_delegate.h"
#include "views/model_tree_model.h"

namespace leme::views {

ModelTreePanel::ModelTreePanel(ModelTreeModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
    proxy_ = new QSortFilterProxyModel(this);
    proxy_->setSourceModel(model_);
    proxy_->setRecursiveFilteringEnabled(true);
    proxy_->setAutoAcceptChildRows(true);
    proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
    proxy_->setFilterKeyColumn(ModelTreeModel::NameColumn);
    // Values change 60 times a second; only the name filter decides what is shown.
    proxy_->setDynamicSortFilter(false);

    filter_ = new QLineEdit(this);
    filter_->setPlaceholderText(tr("Filter by name"));
    filter_->setClearButtonEnabled(true);
    connect(filter_, &QLineEdit::textChanged, this, [this](const QString& text) {
        proxy_->setFilterFixedString(text);
        if (!text.isEmpty()) view_->expandAll();
    });

    view_ = new QTreeView(this);
    view_->setModel(proxy_);
    view_->setUniformRowHeights(true);
    view_->setAlternatingRowColors(true);
    view_->setDragEnabled(true);
    view_->setDragDropMode(QAbstractItemView::DragOnly);
    view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked);
    view_->setContextMenuPolicy(Qt::CustomContextMenu);
    view_->header()->setStretchLastSection(false);
    view_->header()->setSectionResizeMode(ModelTreeModel::NameColumn, QHeaderView::Interactive);
    view_->header()->setSectionResizeMode(ModelTreeModel::ValueColumn, QHeaderView::Stretch);
    view_->setColumnWidth(ModelTreeModel::NameColumn, 280);
    view_->setColumnWidth(ModelTreeModel::UnitColumn, 60);
    view_->setColumnWidth(ModelTreeModel::KindColumn, 160);
    view_->setColumnWidth(ModelTreeModel::ForcedColumn, 60);
    // Each cell's text laid out once: names, units and kinds never change, and most values
    // (the parameters) do not from one frame to the next.
    view_->setItemDelegate(new CachedTextDelegate(view_));
    connect(view_, &QTreeView::customContextMenuRequested, this, &ModelTreePanel::showContextMenu);
    connect(model_, &ModelTreeModel::valuesChanged, this, &ModelTreePanel::repaintValues);
    connect(model_, &QAbstractItemModel::modelReset, view_, [this] {
        // Models open one level deep: instances and their fields, not every element.
        for (int row = 0; row < proxy_->rowCount(); ++row) view_->expand(proxy_->index(row, 0));
    });

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(filter_);
    layout->addWidget(view_);
}

void ModelTreePanel::repaintValues(bool forcingChanged) {
    // The rows on screen are painted again (nothing is painted while the panel is hidden). A
    // forced row is bold and coloured whole; otherwise only the value column's text changed,
    // and the other columns are not laid out again: text shaping was most of the tree's paint,
    // a few ms a frame.
    QWidget* viewport = view_->viewport();
    if (forcingChanged) return viewport->update();
    const QHeaderView* header = view_->header();
    viewport->update(QRect(header->sectionViewportPosition(ModelTreeModel::ValueColumn), 0,
                           header->sectionSize(ModelTreeModel::ValueColumn), viewport->height()));
}

QModelIndex ModelTreePanel::sourceIndex(const QModelIndex& viewIndex) const {
    return proxy_->mapToSource(viewIndex);
}

QModelIndex ModelTreePanel::viewIndexOfPath(const QString& path) const {
    return proxy_->mapFromSource(model_->indexOfPath(path));
}

void ModelTreePanel::showContextMenu(const QPoint& position) {
    const QModelIndex source = sourceIndex(view_->indexAt(position));
    if (!source.isValid()) return;
    const auto kind = model_->nodeKind(source);
    const QString path = model_->pathOf(source);
    QMenu menu(this);
    if (kind == ModelTreeModel::NodeKind::Field || kind == ModelTreeModel::NodeKind::Element) {
        menu.addAction(tr("Set value…"), this,
                       [this, source] { askAndSteer(source, SteeringAction::Set); });
        menu.addAction(tr("Force…"), this,
                       [this, source] { askAndSteer(source, SteeringAction::Force); });
        QAction* unforce = menu.addAction(tr("Unforce"), this, [this, source] {
            model_->steer(source, SteeringAction::Unforce);
        });
        unforce->setEnabled(model_->isForced(source));
        if (model_->isInput(source)) {
            menu.addSeparator();
            menu.addAction(tr("Link from…"), this, [this, source] {
                bool ok = false;
                const QString from = QInputDialog::getText(
                    this, tr("Link into %1").arg(model_->pathOf(source)),
                    tr("Output (Instance.Field, or Instance.Field[i] for one element):"),
                    QLineEdit::Normal, {}, &ok);
                if (ok && !from.trimmed().isEmpty())
                    model_->steer(source, SteeringAction::Link, from);
            });
            menu.addAction(tr("Unlink"), this,
                           [this, source] { model_->steer(source, SteeringAction::Unlink); });
        }
        menu.addSeparator();
        menu.addAction(tr("Plot"), this, [this, path] { Q_EMIT plotRequested(path); });
        menu.addAction(tr("Bind a widget…"), this, [this, path] { Q_EMIT bindRequested(path); });
        menu.addAction(tr("Add a breakpoint…"), this, [this, source, path] {
            Q_EMIT breakpointRequested(path, model_->valueTextOf(source));
        });
        menu.addAction(tr("Dependencies…"), this, [this, source] { showDependencies(source); });
    } else if (kind == ModelTreeModel::NodeKind::EntryPoint) {
        menu.addAction(tr("Trigger"), this,
                       [this, source] { model_->steer(source, SteeringAction::Trigger); });
    }
    menu.addAction(tr("Copy path"), this, [path] { QApplication::clipboard()->setText(path); });
    menu.exec(view_->viewport()->mapToGlobal(position));
}

void ModelTreePanel::showDependencies(const QModelIndex& source) {
    const ModelTreeModel::Dependencies d = model_->dependenciesOf(source);
    const QString none = tr("(nothing)");
    const QString text =
        tr("Depends on:\n  %1\n\nAffects, directly or through links:\n  %2")
            .arg(d.dependsOn.isEmpty() ? none : d.dependsOn.join(QStringLiteral("\n  ")),
                 d.affects.isEmpty() ? none : d.affects.join(QStringLiteral("\n  ")));
    QMessageBox box(QMessageBox::Information, tr("Dependencies of %1").arg(model_->pathOf(source)),
                    text, QMessageBox::Close, this);
    box.exec();
}

void ModelTreePanel::askAndSteer(const QModelIndex& source, SteeringAction steering) {
    const QString path = model_->pathOf(source);
    const QString title =
        steering == SteeringAction::Force ? tr("Force %1").arg(path) : tr("Set %1").arg(path);
    bool ok = false;
    const QString text = QInputDialog::getText(this, title, tr("Value:"), QLineEdit::Normal,
                                               model_->valueTextOf(source), &ok);
    if (ok) model_->steer(source, steering, text);
}

}  // namespace leme::views
