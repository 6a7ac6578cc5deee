#pragma once
// The instance hierarchy as the kernel published it (thesis Fig 5.12): models (composite children
// nested), their fields and entry points, vector/quaternion/array fields expanded to elements.
// The rows come once a load (ModelTreeStructure, read on the simulation thread); values and
// forcing from each frame.
// Edits become steering commands; a refusal is kept on the row and shown in red with its reason.

#include <QAbstractItemModel>
#include <QHash>
#include <QString>

#include "kernel/steering_command.h"
#include "views/command_sender.h"
#include "views/model_tree_structure.h"
#include "views/simulation_frame.h"

namespace leme {
class Simulator;
}  // namespace leme

namespace leme::views {

class ModelTreeModel : public QAbstractItemModel {
    Q_OBJECT
  public:
    enum Column { NameColumn, ValueColumn, UnitColumn, KindColumn, ForcedColumn, ColumnCount };
    using NodeKind = ModelTreeStructure::NodeKind;
    // The steering path of a row ("Inst.Field", "Inst.Field[2]", "Inst.EntryPoint").
    static constexpr int PathRole = Qt::UserRole + 1;
    static const char* const kFieldPathsMimeType;

    explicit ModelTreeModel(QObject* parent = nullptr);

    // The tree of a loaded scenario: its rows, the layout of its frames, where edits go. Rows
    // the same as those shown (ModelTreeStructure::sameRowsAs: the same scenario opened again)
    // are taken without a reset, so the tree keeps what is expanded, selected and scrolled to.
    void setStructure(ModelTreeStructure structure, const FrameLayout* layout,
                      CommandSender* sender);
    void clear();
    // The scenario closes: its values, units and steering go with it, the rows stay (names
    // only) until the next scenario's replace them. One reset a reload, not two: a reset of
    // the tree's thousand rows is a few ms of the GUI thread.
    void detach();
    void showFrame(const SimulationFrame& frame);
    bool showsRowsOf(const ModelTreeStructure& structure) const {
        return rows_.sameRowsAs(structure);
    }

    NodeKind nodeKind(const QModelIndex& index) const;
    QString pathOf(const QModelIndex& index) const;
    QString valueTextOf(const QModelIndex& index) const;  // from the latest frame
    bool isForced(const QModelIndex& index) const;
    QString refusalOf(const QModelIndex& index) const;
    QModelIndex indexOfPath(const QString& path) const;  // column 0; invalid when unknown
    // What a field is computed from (its direct sources) and what it affects, directly or
    // through links (thesis Fig 6.22), as the scenario was loaded.
    struct Dependencies {
        QStringList dependsOn;
        QStringList affects;
    };
    Dependencies dependenciesOf(const QModelIndex& index) const;
    using DependencyMap = QHash<QString, Dependencies>;  // by field path
    // Reads the simulator's dependency graph (declared + links). Call where the simulator may
    // be read: the GUI thread before the run starts, or the simulation thread.
    static DependencyMap readDependencies(const Simulator& simulator);
    // The graph as it is now: at load and after the wiring changed (read on the simulation
    // thread, as the links may change while the GUI runs).
    void setDependencies(DependencyMap dependencies) { dependencies_ = std::move(dependencies); }

    bool isInput(const QModelIndex& index) const;
    // Sends a command for a row (set, force, unforce, trigger; link: valueText is the source
    // output, unlink); the answer comes back as steeringAnswered.
    void steer(const QModelIndex& index, SteeringAction action, const QString& valueText = {});

    // QAbstractItemModel
    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;

  Q_SIGNALS:
    // A new frame's values are shown: every value may have changed, and with `forcingChanged`
    // the forced marks and colours too. One signal rather than dataChanged per parent: a tree
    // view maps each dataChanged to rows by a search through its items, and the hundreds of them
    // a frame made were a quarter of the GUI thread's time at 60 frames a second. Names and
    // structure do not change with a frame.
    void valuesChanged(bool forcingChanged);
    // After the kernel answered a command sent from this tree (ok, or its refusal).
    void steeringAnswered(const leme::SteeringCommand& command, bool ok, const QString& message);

  private:
    using Node = ModelTreeStructure::Node;
    const Node* nodeAt(const QModelIndex& index) const;
    QString nodeValueText(const Node& node) const;
    bool nodeForced(const Node& node) const;
    void setRefusal(int node, const QString& refusal);
    QModelIndex indexOfNode(int node, int column) const;

    const FrameLayout* layout_ = nullptr;
    CommandSender* sender_ = nullptr;
    SimulationFrame frame_;
    ModelTreeStructure rows_;
    DependencyMap dependencies_;
    int generation_ = 0;  // answers meant for an earlier tree are dropped
};

}  // namespace leme::views
