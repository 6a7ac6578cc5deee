#pragma once
// The rows of the model tree as a loaded simulator publishes them (thesis Fig 5.12): models
// (composite children nested), their fields, the elements of vector/quaternion/array fields,
// and entry points. Reading them walks all the scenario's metadata and makes a string or two a
// row (1107 rows in the baseline, 5 to 13 ms beside a running simulation), so the simulation
// thread reads them once at load and the GUI thread's tree takes them whole.

#include <QHash>
#include <QString>
#include <QStringList>
#include <cstddef>
#include <vector>

namespace leme {
class Model;
class Simulator;
}  // namespace leme

namespace leme::views {

struct ModelTreeStructure {
    enum class NodeKind { Model, Field, Element, EntryPoint };
    struct Node {
        NodeKind kind = NodeKind::Model;
        QString name;
        QString path;  // the steering path: "Inst.Field", "Inst.Field[2]", "Inst.EntryPoint"
        int parent = -1;
        int row = 0;
        std::vector<int> children;
        std::size_t fieldIndex = 0;  // Field and Element: the index in Simulator::fields()
        std::size_t element = 0;     // Element
        QString kindText;            // Model: its type; EntryPoint: its description
        QString refusal;             // the kernel's last refusal for this row (the tree's own)
    };

    std::vector<Node> nodes;
    std::vector<int> topLevel;
    QHash<QString, int> nodeOfPath;
    // For the console's completions: every published field and every entry point, by path.
    QStringList fieldPaths;
    QStringList entryPointPaths;

    // Metadata only; call where the simulator may be read (the simulation thread, or before
    // it runs).
    static ModelTreeStructure read(const Simulator& simulator);
    // The same rows, in the same places, for the same fields (the refusals aside): the same
    // scenario opened again, its models and fields unchanged, so the tree's indexes stay valid.
    bool sameRowsAs(const ModelTreeStructure& other) const;

    std::vector<int>& childrenOf(int node) {
        return node < 0 ? topLevel : nodes[static_cast<std::size_t>(node)].children;
    }
    const std::vector<int>& childrenOf(int node) const {
        return node < 0 ? topLevel : nodes[static_cast<std::size_t>(node)].children;
    }

  private:
    int add(Node node);
    void addModel(const Model& model, int parent,
                  const QHash<const void*, std::size_t>& fieldIndexOf);
};

}  // namespace leme::views
