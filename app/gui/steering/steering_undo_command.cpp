#include "app/gui/steering/steering_undo_command.h"

#include <algorithm>

#include "kernel/journal.h"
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
      steps_{{command, inverse(command, previousValue, wasForced)}},
      answer_(std::move(answer)),
      gesture_(gesture) {
    setDescription();
    if (!steps_.front().inverse && command.action != SteeringAction::Trigger) setObsolete(true);
}

void SteeringUndoCommand::setDescription() {
    QString text = describe(steps_.front().command);
    if (steps_.size() > 1) text += QStringLiteral(" (+%1)").arg(steps_.size() - 1);
    setText(text);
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
        case SteeringAction::Reschedule:  // previousValue: "PERIOD OFFSET" it replaced
        case SteeringAction::Assign: {    // previousValue: the thread it left
            // Frames do not hold them: the scheduler panel passes what it read.
            SteeringCommand back;
            std::size_t bad = 0;
            std::string why;
            if (previousValue.isEmpty() ||
                !parseSteeringArguments(command.action,
                                        command.target + ' ' + previousValue.toStdString(), back,
                                        bad, why)) {
                return std::nullopt;
            }
            return back;
        }
        case SteeringAction::Trigger:
        case SteeringAction::Unlink:  // the undo would need the link it removed
        case SteeringAction::Reload:  // and this the code it replaced
            return std::nullopt;
    }
    return std::nullopt;
}

bool SteeringUndoCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const SteeringUndoCommand*>(other);
    if (!next || gesture_ <= 0 || next->gesture_ != gesture_) return false;
    for (const Step& step : next->steps_) {
        auto same = [&](const Step& mine) {
            return mine.command.target == step.command.target &&
                   mine.command.action == step.command.action &&
                   mine.command.source == step.command.source;
        };
        if (auto it = std::find_if(steps_.begin(), steps_.end(), same); it != steps_.end()) {
            it->command = step.command;  // the inverse stays: back to before the gesture
        } else {
            steps_.push_back(step);
        }
    }
    setDescription();
    return true;
}

void SteeringUndoCommand::undo() {
    for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) {
        if (it->inverse) sender_.send(*it->inverse, answer_);
    }
    for (const Step& step : steps_) {
        if (step.command.action == SteeringAction::Trigger) sender_.send(step.command, answer_);
    }
    applied_ = false;
}

void SteeringUndoCommand::redo() {
    if (applied_) return;
    for (const Step& step : steps_) {
        if (step.command.action != SteeringAction::Trigger) sender_.send(step.command, answer_);
    }
    for (const Step& step : steps_) {
        if (step.command.action == SteeringAction::Trigger) sender_.send(step.command, answer_);
    }
    applied_ = true;
}

}  // namespace leme::gui
