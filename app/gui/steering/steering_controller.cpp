#include "app/gui/steering/steering_controller.h"

#include <QPointer>
#include <QUndoStack>

#include "app/gui/steering/steering_undo_command.h"
#include "kernel/field.h"
#include "views/simulation_frame.h"

namespace leme::gui {

SteeringController::SteeringController(views::CommandSender& kernel, QUndoStack& undo,
                                       QObject* parent)
    : QObject(parent), kernel_(kernel), undo_(undo) {}

void SteeringController::setFrames(const views::FrameLayout* layout,
                                   const views::SimulationFrame* frame) {
    layout_ = layout;
    frame_ = frame;
    fieldIndex_.clear();
    if (!layout_) return;
    for (std::size_t i = 0; i < layout_->fieldCount(); ++i) {
        fieldIndex_.insert(QString::fromStdString(layout_->field(i).path()), int(i));
    }
}

void SteeringController::setPlayback(bool playing, const QString& reason) {
    playing_ = playing;
    playbackReason_ = reason;
}

bool SteeringController::previousOf(const SteeringCommand& command, QString& value,
                                    bool& forced) const {
    if (!layout_ || !frame_ || !layout_->holds(*frame_)) return false;
    const auto address = parseFieldAddress(command.target);
    if (!address) return false;
    const auto it = fieldIndex_.constFind(QString::fromStdString(address->path));
    if (it == fieldIndex_.constEnd()) return false;
    const auto index = static_cast<std::size_t>(*it);
    if (address->element) {
        if (*address->element >= layout_->field(index).count()) return false;
        value = layout_->elementText(*frame_, index, *address->element);
        forced = layout_->isForced(*frame_, index, *address->element);
    } else {
        value = layout_->valueText(*frame_, index);
        forced = layout_->anyForced(*frame_, index);
    }
    return true;
}

bool SteeringController::refuseInPlayback(const SteeringCommand& command, const Answer& answer) {
    if (!playing_) return false;
    const QString reason =
        playbackReason_.isEmpty()
            ? tr("Steering is off while a recorded session plays back: use Branch here to steer "
                 "from this moment")
            : playbackReason_;
    if (answer) answer(Result::failure(reason.toStdString()));
    Q_EMIT answered(command, false, reason);
    Q_EMIT refusedInPlayback(reason);
    return true;
}

void SteeringController::dispatch(const SteeringCommand& command, Answer answer) {
    QPointer<SteeringController> self(this);
    kernel_.send(command, [self, command, answer = std::move(answer)](const Result& result) {
        if (answer) answer(result);
        if (self) Q_EMIT self->answered(command, result.ok, QString::fromStdString(result.message));
    });
}

void SteeringController::send(const SteeringCommand& command, Answer answer) {
    send(command, 0, std::move(answer));
}

void SteeringController::send(const SteeringCommand& command, int gesture, Answer answer) {
    Previous previous;
    previousOf(command, previous.value, previous.forced);
    sendRecorded(command, gesture, previous, std::move(answer));
}

void SteeringController::send(const SteeringCommand& command, int gesture, const Previous& previous,
                              Answer answer) {
    sendRecorded(command, gesture, previous, std::move(answer));
}

bool SteeringController::topIsGesture(int gesture) const {
    if (gesture <= 0 || undo_.index() == 0) return false;
    const auto* top = dynamic_cast<const SteeringUndoCommand*>(undo_.command(undo_.index() - 1));
    return top && top->gesture() == gesture;
}

void SteeringController::sendRecorded(const SteeringCommand& command, int gesture,
                                      const Previous& previous, Answer answer) {
    if (refuseInPlayback(command, answer)) return;
    // A trigger has no inverse: it joins its gesture's entry (to be fired again), or none.
    const bool undoable =
        SteeringUndoCommand::inverse(command, previous.value, previous.forced).has_value();
    QPointer<SteeringController> self(this);
    dispatch(command, [self, command, gesture, undoable, previous,
                       answer = std::move(answer)](const Result& result) {
        if (answer) answer(result);
        if (!self || !result.ok) return;
        const bool joins = command.action == SteeringAction::Trigger && self->topIsGesture(gesture);
        if (!undoable && !joins) return;
        // Undo and redo answer through answered(), like any command.
        self->undo_.push(new SteeringUndoCommand(self->unrecorded_, command, previous.value,
                                                 previous.forced, {}, gesture));
    });
}

void SteeringController::Unrecorded::send(const SteeringCommand& command, Answer answer) {
    if (owner_.refuseInPlayback(command, answer)) return;
    owner_.dispatch(command, std::move(answer));
}

}  // namespace leme::gui
