#include "app/gui/steering/steering_undo_command.h"

#include "kernel/literal.h"

namespace leme::gui {

namespace {

QString describe(const SteeringCommand& command) {
    return QString::fromLatin1(steeringActionName(command.action)) + QLatin1Char(' ') +
           QString::fromStdString(command.argumentsText());
}

}  // namespace

SteeringUndoCommand::SteeringUndoCommand(views::CommandSender& sender,
                                         const SteeringCommand& command,
                                         const QString& previousValue, bool wasForced,
                                         views::CommandSender::Answer answer, int gesture)
    : sender_(sender),
      command_(command),
      inverse_(inverse(command, previousValue, wasForced)),
      answer_(std::move(answer)),
      gesture_(gesture) {
    setText(describe(command));
    if (!inverse_) setObsolete(true);
}

std::optional<SteeringCommand> SteeringUndoCommand::inverse(const SteeringCommand& command,
                                                            const QString& previousValue,
                                                            bool wasForced) {
    const auto previous = parseLiteral(previousValue.toStdString());
    switch (command.action) {
        case SteeringAction::Set:
            if (!previous) return std::nullopt;
            return SteeringCommand{SteeringAction::Set, command.target, *previous};
        case SteeringAction::Force:
            if (!wasForced) return SteeringCommand{SteeringAction::Unforce, command.target, {}};
            if (!previous) return std::nullopt;
            return SteeringCommand{SteeringAction::Force, command.target, *previous};
        case SteeringAction::Unforce:
            if (!wasForced || !previous) return std::nullopt;
            return SteeringCommand{SteeringAction::Force, command.target, *previous};
        case SteeringAction::Link:
            return SteeringCommand{SteeringAction::Unlink, command.target, {}};
        case SteeringAction::Trigger:
        case SteeringAction::Unlink:      // the undo would need the link it removed
        case SteeringAction::Reschedule:  // and this the period it replaced
            return std::nullopt;
    }
    return std::nullopt;
}

bool SteeringUndoCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const SteeringUndoCommand*>(other);
    if (!next || next->gesture_ != gesture_ || next->command_.target != command_.target ||
        next->command_.action != command_.action) {
        return false;
    }
    // Undo goes back to before the gesture (this entry's inverse); redo to its last value.
    command_ = next->command_;
    setText(next->text());
    return true;
}

void SteeringUndoCommand::undo() {
    if (inverse_) sender_.send(*inverse_, answer_);
    applied_ = false;
}

void SteeringUndoCommand::redo() {
    if (applied_) return;
    sender_.send(command_, answer_);
    applied_ = true;
}

}  // namespace leme::gui
