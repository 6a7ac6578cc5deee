#include "views/model_tree_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QMimeData>
#include <QPointer>

#include "kernel/field.h"
#include "kernel/literal.h"
#include "kernel/simulator.h"

namespace leme::views {

const char* const ModelTreeModel::kFieldPathsMimeType = "application/x-leme-field-paths";

namespace {

QString fieldKindText(FieldKind kind) {
    switch (kind) {
        case FieldKind::Input:
            return ModelTreeModel::tr("input");
        case FieldKind::Output:
            return ModelTreeModel::tr("output");
        case FieldKind::Parameter:
            return ModelTreeModel::tr("parameter");
    }
    return {};
}

}  // namespace

ModelTreeModel::ModelTreeModel(QObject* parent) : QAbstractItemModel(parent) {}

void ModelTreeModel::setStructure(ModelTreeStructure structure, const FrameLayout* layout,
                                  CommandSender* sender) {
    const bool sameRows = rows_.sameRowsAs(structure);
    if (!sameRows) beginResetModel();
    ++generation_;
    rows_ = std::move(structure);
    frame_ = {};
    layout_ = layout;
    sender_ = sender;
    // Read on the simulation thread, after the links may change (setDependencies).
    dependencies_.clear();
    if (!sameRows) {
        endResetModel();
        return;
    }
    Q_EMIT valuesChanged(true);  // whole rows: the old run's refusals and forcing went with it
}

void ModelTreeModel::clear() { setStructure({}, nullptr, nullptr); }

void ModelTreeModel::detach() {
    ++generation_;
    frame_ = {};
    layout_ = nullptr;
    sender_ = nullptr;
    dependencies_.clear();
    Q_EMIT valuesChanged(true);
}

void ModelTreeModel::showFrame(const SimulationFrame& frame) {
    if (!layout_ || !layout_->holds(frame)) return;
    const bool forcingChanged = frame.forced != frame_.forced;
    frame_ = frame;
    Q_EMIT valuesChanged(forcingChanged);
}

const ModelTreeModel::Node* ModelTreeModel::nodeAt(const QModelIndex& index) const {
    if (!index.isValid() || index.model() != this) return nullptr;
    const auto id = static_cast<std::size_t>(index.internalId());
    return id < rows_.nodes.size() ? &rows_.nodes[id] : nullptr;
}

QModelIndex ModelTreeModel::indexOfNode(int node, int column) const {
    return createIndex(rows_.nodes[static_cast<std::size_t>(node)].row, column,
                       static_cast<quintptr>(node));
}

QModelIndex ModelTreeModel::index(int row, int column, const QModelIndex& parent) const {
    if (column < 0 || column >= ColumnCount || row < 0) return {};
    const int parentNode = parent.isValid() ? static_cast<int>(parent.internalId()) : -1;
    const auto& children = rows_.childrenOf(parentNode);
    if (static_cast<std::size_t>(row) >= children.size()) return {};
    return createIndex(row, column, static_cast<quintptr>(children[static_cast<std::size_t>(row)]));
}

QModelIndex ModelTreeModel::parent(const QModelIndex& child) const {
    const Node* node = nodeAt(child);
    if (!node || node->parent < 0) return {};
    return indexOfNode(node->parent, 0);
}

int ModelTreeModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() && parent.column() != 0) return 0;
    const int parentNode = parent.isValid() ? static_cast<int>(parent.internalId()) : -1;
    return static_cast<int>(rows_.childrenOf(parentNode).size());
}

int ModelTreeModel::columnCount(const QModelIndex&) const { return ColumnCount; }

QString ModelTreeModel::nodeValueText(const Node& node) const {
    if (!layout_) return {};
    switch (node.kind) {
        case NodeKind::Field:
            return layout_->valueText(frame_, node.fieldIndex);
        case NodeKind::Element:
            return layout_->elementText(frame_, node.fieldIndex, node.element);
        case NodeKind::Model:
        case NodeKind::EntryPoint:
            return {};
    }
    return {};
}

bool ModelTreeModel::nodeForced(const Node& node) const {
    if (!layout_) return false;
    if (node.kind == NodeKind::Field) return layout_->anyForced(frame_, node.fieldIndex);
    if (node.kind == NodeKind::Element) {
        return layout_->isForced(frame_, node.fieldIndex, node.element);
    }
    return false;
}

QVariant ModelTreeModel::data(const QModelIndex& index, int role) const {
    const Node* node = nodeAt(index);
    if (!node) return {};
    const bool isFieldLike = node->kind == NodeKind::Field || node->kind == NodeKind::Element;
    const Field* field = isFieldLike && layout_ ? &layout_->field(node->fieldIndex) : nullptr;
    switch (role) {
        case Qt::DisplayRole:
        case Qt::EditRole:
            switch (index.column()) {
                case NameColumn:
                    return node->name;
                case ValueColumn:
                    return nodeValueText(*node);
                case UnitColumn:
                    return field ? QString::fromStdString(field->meta().unit) : QString();
                case KindColumn:
                    if (field) {
                        return node->kind == NodeKind::Element
                                   ? QString()
                                   : fieldKindText(field->meta().kind) + QStringLiteral(" · ") +
                                         QString::fromStdString(
                                             fieldTypeName(field->type(), field->count()));
                    }
                    return node->kind == NodeKind::EntryPoint ? tr("entry point") : node->kindText;
                case ForcedColumn:
                    return nodeForced(*node) ? tr("forced") : QString();
                default:
                    return {};
            }
        case Qt::ToolTipRole:
            if (!node->refusal.isEmpty()) return node->refusal;
            if (field) {
                QString tip = QString::fromStdString(field->meta().description);
                const Dependencies d = dependenciesOf(index);
                if (!d.dependsOn.isEmpty())
                    tip += QStringLiteral("\n") +
                           tr("Depends on: %1").arg(d.dependsOn.join(QStringLiteral(", ")));
                if (!d.affects.isEmpty()) {
                    tip +=
                        QStringLiteral("\n") +
                        tr("Affects (%1 in all): %2").arg(d.affects.size()).arg(d.affects.first());
                }
                return tip;
            }
            if (node->kind == NodeKind::EntryPoint) return node->kindText;
            return node->path;
        case Qt::FontRole:
            if (nodeForced(*node)) {
                QFont bold;
                bold.setBold(true);
                return bold;
            }
            return {};
        case Qt::ForegroundRole:
            if (!node->refusal.isEmpty()) return QBrush(QColor(0xc0, 0x10, 0x10));
            if (nodeForced(*node)) return QBrush(QColor(0xb0, 0x50, 0x00));
            return {};
        case PathRole:
            return node->path;
        default:
            return {};
    }
}

bool ModelTreeModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    const Node* node = nodeAt(index);
    if (!node || role != Qt::EditRole || index.column() != ValueColumn) return false;
    if (node->kind != NodeKind::Field && node->kind != NodeKind::Element) return false;
    steer(index, SteeringAction::Set, value.toString());
    return true;  // the value itself arrives with the next frame, if the kernel applies it
}

Qt::ItemFlags ModelTreeModel::flags(const QModelIndex& index) const {
    const Node* node = nodeAt(index);
    if (!node) return Qt::NoItemFlags;
    Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    const bool isFieldLike = node->kind == NodeKind::Field || node->kind == NodeKind::Element;
    if (isFieldLike) flags |= Qt::ItemIsDragEnabled;
    if (isFieldLike && index.column() == ValueColumn) flags |= Qt::ItemIsEditable;
    return flags;
}

QVariant ModelTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case NameColumn:
            return tr("Name");
        case ValueColumn:
            return tr("Value");
        case UnitColumn:
            return tr("Unit");
        case KindColumn:
            return tr("Kind");
        case ForcedColumn:
            return tr("Forced");
        default:
            return {};
    }
}

QStringList ModelTreeModel::mimeTypes() const {
    return {QString::fromLatin1(kFieldPathsMimeType), QStringLiteral("text/plain")};
}

QMimeData* ModelTreeModel::mimeData(const QModelIndexList& indexes) const {
    QStringList paths;
    for (const QModelIndex& index : indexes) {
        const Node* node = nodeAt(index);
        if (!node || index.column() != NameColumn) continue;
        if (node->kind == NodeKind::Field || node->kind == NodeKind::Element) paths << node->path;
    }
    if (paths.isEmpty()) return nullptr;
    auto* mime = new QMimeData;
    mime->setData(QString::fromLatin1(kFieldPathsMimeType), paths.join(QLatin1Char('\n')).toUtf8());
    mime->setText(paths.join(QLatin1Char('\n')));
    return mime;
}

ModelTreeModel::NodeKind ModelTreeModel::nodeKind(const QModelIndex& index) const {
    const Node* node = nodeAt(index);
    return node ? node->kind : NodeKind::Model;
}

QString ModelTreeModel::pathOf(const QModelIndex& index) const {
    const Node* node = nodeAt(index);
    return node ? node->path : QString();
}

QString ModelTreeModel::valueTextOf(const QModelIndex& index) const {
    const Node* node = nodeAt(index);
    return node ? nodeValueText(*node) : QString();
}

bool ModelTreeModel::isForced(const QModelIndex& index) const {
    const Node* node = nodeAt(index);
    return node && nodeForced(*node);
}

QString ModelTreeModel::refusalOf(const QModelIndex& index) const {
    const Node* node = nodeAt(index);
    return node ? node->refusal : QString();
}

QModelIndex ModelTreeModel::indexOfPath(const QString& path) const {
    const auto found = rows_.nodeOfPath.constFind(path);
    return found == rows_.nodeOfPath.constEnd() ? QModelIndex() : indexOfNode(found.value(), 0);
}

void ModelTreeModel::setRefusal(int node, const QString& refusal) {
    auto& n = rows_.nodes[static_cast<std::size_t>(node)];
    if (n.refusal == refusal) return;
    n.refusal = refusal;
    Q_EMIT dataChanged(indexOfNode(node, NameColumn), indexOfNode(node, ForcedColumn),
                       {Qt::ToolTipRole, Qt::ForegroundRole});
}

ModelTreeModel::DependencyMap ModelTreeModel::readDependencies(const Simulator& simulator) {
    // Each path is made once and shared by every list that names it: the lists name tens of
    // thousands of fields in all (`affects` is transitive), and freeing as many strings of their
    // own held the GUI thread 4 to 9 ms at each reload.
    QHash<const Field*, QString> pathOf;
    pathOf.reserve(static_cast<qsizetype>(simulator.fields().size()));
    for (const Field* f : simulator.fields()) pathOf.insert(f, QString::fromStdString(f->path()));
    const auto path = [&pathOf](const Field* f) {
        const auto found = pathOf.constFind(f);
        return found != pathOf.constEnd() ? found.value() : QString::fromStdString(f->path());
    };
    DependencyMap map;
    for (const Field* f : simulator.fields()) {
        Dependencies& d = map[pathOf.value(f)];
        for (const Field* s : simulator.directSources(*f)) d.dependsOn << path(s);
        for (const Field* a : simulator.affectedBy(*f)) d.affects << path(a);
    }
    return map;
}

bool ModelTreeModel::isInput(const QModelIndex& index) const {
    const Node* node = nodeAt(index);
    if (!node || !layout_ || (node->kind != NodeKind::Field && node->kind != NodeKind::Element))
        return false;
    return layout_->field(node->fieldIndex).meta().kind == FieldKind::Input;
}

ModelTreeModel::Dependencies ModelTreeModel::dependenciesOf(const QModelIndex& index) const {
    const Node* node = nodeAt(index);
    if (!node || (node->kind != NodeKind::Field && node->kind != NodeKind::Element)) return {};
    QString path = node->path;
    if (node->kind == NodeKind::Element) path = path.left(path.lastIndexOf(QLatin1Char('[')));
    return dependencies_.value(path);
}

void ModelTreeModel::steer(const QModelIndex& index, SteeringAction action,
                           const QString& valueText) {
    const Node* node = nodeAt(index);
    if (!node || !sender_) return;
    const int id = static_cast<int>(index.internalId());
    SteeringCommand command;
    command.action = action;
    command.target = node->path.toStdString();
    if (action == SteeringAction::Link) command.source = valueText.trimmed().toStdString();
    if (command.needsValue()) {
        LiteralError error;
        const auto literal = parseLiteral(valueText.trimmed().toStdString(), &error);
        if (!literal) {
            const QString message =
                tr("%1: not a value: %2").arg(node->path, QString::fromStdString(error.message));
            setRefusal(id, message);
            Q_EMIT steeringAnswered(command, false, message);
            return;
        }
        command.value = *literal;
    }
    QPointer<ModelTreeModel> self(this);
    const int generation = generation_;
    // Undo and the answer's report are the steering path's (the sender): the row keeps only
    // the refusal, shown in red.
    sender_->send(command, [self, generation, id, command](const Result& result) {
        if (!self || self->generation_ != generation) return;
        const QString message = QString::fromStdString(result.message);
        self->setRefusal(id, result.ok ? QString() : message);
        Q_EMIT self->steeringAnswered(command, result.ok, message);
    });
}

}  // namespace leme::views
