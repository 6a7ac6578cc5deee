#pragma once
// One user gesture on the undo stack: its applied steering commands. Undo sends each target's
// inverse (the value before the gesture, or unforce) rather than rewinding anything, so the
// journal stays the true record of what the simulation saw, then fires the gesture's triggers
// again (an orbital element undone must recompute the state vector); redo sends each target's
// last command, then the triggers.

#include <QUndoCommand>
#include <optional>
#include <vector>

#include "kernel/steering_command.h"
#include "views/command_sender.h"

namespace leme::gui {

class SteeringUndoCommand : public QUndoCommand {
  public:
    // `command` was already applied; `previousValue`/`wasForced` describe the target before it.
    // Entries of the same `gesture` (> 0) merge, whatever their targets: a drag is one entry.
    SteeringUndoCommand(views::CommandSender& sender, const SteeringCommand& command,
                        const QString& previousValue, bool wasForced,
                        views::CommandSender::Answer answer, int gesture = 0);

    void undo() override;
    void redo() override;
    int id() const override { return gesture_ > 0 ? 1 : -1; }
    bool mergeWith(const QUndoCommand* other) override;
    int gesture() const { return gesture_; }

    // The inverse of `command` given what the target was before; nothing for a trigger.
    static std::optional<SteeringCommand> inverse(const SteeringCommand& command,
                                                  const QString& previousValue, bool wasForced);

  private:
    struct Step {
        SteeringCommand command;                 // the last one of the gesture on this target
        std::optional<SteeringCommand> inverse;  // back to before the gesture's first
    };
    void setDescription();

    views::CommandSender& sender_;
    std::vector<Step> steps_;  // targets in the order the gesture first touched them
    views::CommandSender::Answer answer_;
    bool applied_ = true;  // the first redo() (QUndoStack::push) must not send it again
    int gesture_ = 0;
};

}  // namespace leme::gui
