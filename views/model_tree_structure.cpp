#include "views/model_tree_structure.h"

#include "kernel/field.h"
#include "kernel/model.h"
#include "kernel/simulator.h"

namespace leme::views {

ModelTreeStructure ModelTreeStructure::read(const Simulator& simulator) {
    ModelTreeStructure structure;
    QHash<const void*, std::size_t> fieldIndexOf;
    fieldIndexOf.reserve(static_cast<qsizetype>(simulator.fields().size()));
    for (std::size_t i = 0; i < simulator.fields().size(); ++i) {
        const Field* field = simulator.fields()[i];
        fieldIndexOf.insert(field, i);
        structure.fieldPaths << QString::fromStdString(field->path());
    }
    for (const auto& model : simulator.models()) structure.addModel(*model, -1, fieldIndexOf);
    return structure;
}

bool ModelTreeStructure::sameRowsAs(const ModelTreeStructure& other) const {
    if (topLevel != other.topLevel || nodes.size() != other.nodes.size() ||
        fieldPaths != other.fieldPaths || entryPointPaths != other.entryPointPaths)
        return false;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Node& a = nodes[i];
        const Node& b = other.nodes[i];
        if (a.kind != b.kind || a.parent != b.parent || a.row != b.row ||
            a.fieldIndex != b.fieldIndex || a.element != b.element || a.children != b.children ||
            a.name != b.name || a.path != b.path || a.kindText != b.kindText)
            return false;
    }
    return true;
}

int ModelTreeStructure::add(Node node) {
    const int id = static_cast<int>(nodes.size());
    auto& siblings = childrenOf(node.parent);
    node.row = static_cast<int>(siblings.size());
    siblings.push_back(id);
    nodeOfPath.insert(node.path, id);
    nodes.push_back(std::move(node));
    return id;
}

void ModelTreeStructure::addModel(const Model& model, int parent,
                                  const QHash<const void*, std::size_t>& fieldIndexOf) {
    Node modelNode;
    modelNode.kind = NodeKind::Model;
    modelNode.name = QString::fromStdString(model.name());
    modelNode.path = QString::fromStdString(model.path());
    modelNode.parent = parent;
    modelNode.kindText = QString::fromStdString(model.typeName());
    const int self = add(std::move(modelNode));

    for (const auto& field : model.fields()) {
        const auto found = fieldIndexOf.constFind(field.get());
        if (found == fieldIndexOf.constEnd()) continue;  // not published
        Node fieldNode;
        fieldNode.kind = NodeKind::Field;
        fieldNode.name = QString::fromStdString(field->name());
        fieldNode.path = QString::fromStdString(field->path());
        fieldNode.parent = self;
        fieldNode.fieldIndex = found.value();
        const QString fieldPath = fieldNode.path;
        const int fieldId = add(std::move(fieldNode));
        if (field->isScalar()) continue;
        for (std::size_t e = 0; e < field->count(); ++e) {
            Node elementNode;
            elementNode.kind = NodeKind::Element;
            elementNode.name = QLatin1Char('[') + QString::number(e) + QLatin1Char(']');
            elementNode.path = fieldPath + elementNode.name;
            elementNode.parent = fieldId;
            elementNode.fieldIndex = found.value();
            elementNode.element = e;
            add(std::move(elementNode));
        }
    }
    for (const auto& entry : model.entryPoints()) {
        Node entryNode;
        entryNode.kind = NodeKind::EntryPoint;
        entryNode.name = QString::fromStdString(entry->name);
        entryNode.path = QString::fromStdString(entry->path);
        entryNode.parent = self;
        entryNode.kindText = QString::fromStdString(entry->description);
        entryPointPaths << entryNode.path;
        add(std::move(entryNode));
    }
    for (const auto& child : model.children()) addModel(*child, self, fieldIndexOf);
}

}  // namespace leme::views
