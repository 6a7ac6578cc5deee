#pragma once
// One applied steering command on the undo stack. Undo sends the inverse command (the previous
// value, or unforce) rather than rewinding anything, so the journal stays the true record of what
// the simulation saw; redo sends the command again.

#include <QUndoCommand>
#include <optional>

#include "kernel/steering_command.h"
#include "views/command_sender.h"

namespace leme::gui {

class SteeringUndoCommand : public QUndoCommand {
  public:
    // `command` was already applied; `previousValue`/`wasForced` describe the target before it.
    // Entries of the same `gesture` (> 0) on the same target merge: a drag is one entry.
    SteeringUndoCommand(views::CommandSender& sender, const SteeringCommand& command,
                        const QString& previousValue, bool wasForced,
                        views::CommandSender::Answer answer, int gesture = 0);

    void undo() override;
    void redo() override;
    int id() const override { return gesture_ > 0 ? 1 : -1; }
    bool mergeWith(const QUndoCommand* other) override;

    // The inverse of `command` given what the target was before; nothing for a trigger.
    static std::optional<SteeringCommand> inverse(const SteeringCommand& command,
                                                  const QString& previousValue, bool wasForced);

  private:
    views::CommandSender& sender_;
    SteeringCommand command_;
    std::optional<SteeringCommand> inverse_;
    views::CommandSender::Answer answer_;
    bool applied_ = true;  // the first redo() (QUndoStack::push) must not send it again
    int gesture_ = 0;
};

}  // namespace leme::gui
