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
    SteeringUndoCommand(views::CommandSender& sender, const SteeringCommand& command,
                        const QString& previousValue, bool wasForced,
                        views::CommandSender::Answer answer);

    void undo() override;
    void redo() override;

    // The inverse of `command` given what the target was before; nothing for a trigger.
    static std::optional<SteeringCommand> inverse(const SteeringCommand& command,
                                                  const QString& previousValue, bool wasForced);

  private:
    views::CommandSender& sender_;
    SteeringCommand command_;
    std::optional<SteeringCommand> inverse_;
    views::CommandSender::Answer answer_;
    bool applied_ = true;  // the first redo() (QUndoStack::push) must not send it again
};

}  // namespace leme::gui
