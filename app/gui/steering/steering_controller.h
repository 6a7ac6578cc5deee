#pragma once
// The one path every workbench entry point steers through: the model tree, the console, bound
// widgets, the 3D panel editor, the scheduler and serial OBC panels. It
//   - takes the target's previous value from the latest frame, for undo;
//   - pushes one undo entry per user gesture: the commands of one drag merge into one entry
//     that undoes to the value before the drag and redoes to its last value;
//   - refuses steering while a recorded session plays back, with the reason (the window offers
//     "Branch here", which is how a recorded past is steered);
//   - reports every kernel answer in one place (answered: status bar and event log).

#include <QHash>
#include <QObject>
#include <QString>

#include "kernel/steering_command.h"
#include "views/command_sender.h"

class QUndoStack;

namespace leme::views {
class FrameLayout;
struct SimulationFrame;
}  // namespace leme::views

namespace leme::gui {

class SteeringController : public QObject, public views::CommandSender {
    Q_OBJECT
  public:
    // `kernel` applies the commands (the simulation worker); `undo` takes the entries.
    SteeringController(views::CommandSender& kernel, QUndoStack& undo, QObject* parent = nullptr);

    // Where previous values come from: the scenario's frame layout and the newest frame.
    void setFrames(const views::FrameLayout* layout, const views::SimulationFrame* frame);

    // One command, one gesture (views::CommandSender).
    void send(const SteeringCommand& command, Answer answer) override;
    // A command of gesture `gesture` (from beginGesture()); 0 is a gesture of its own. Every
    // command of a gesture, whatever its target, joins one undo entry; a trigger in it is fired
    // again after the entry is undone or redone.
    void send(const SteeringCommand& command, int gesture, Answer answer);
    // The value the target had before, when the frames cannot tell it: an adapter's input
    // ("@SemiMajorAxis" takes kilometres where the field holds metres).
    struct Previous {
        QString value;
        bool forced = false;
    };
    void send(const SteeringCommand& command, int gesture, const Previous& previous, Answer answer);
    int beginGesture() { return ++lastGesture_; }

    // While a recorded session plays back, every command is refused with `reason`.
    void setPlayback(bool playing, const QString& reason = {});
    bool inPlayback() const { return playing_; }

    // What undo and redo send: through the playback check, without a new undo entry.
    views::CommandSender& unrecorded() { return unrecorded_; }

  Q_SIGNALS:
    void answered(const leme::SteeringCommand& command, bool ok, const QString& message);
    // A command was refused because a session plays back.
    void refusedInPlayback(const QString& reason);

  private:
    class Unrecorded : public views::CommandSender {
      public:
        explicit Unrecorded(SteeringController& owner) : owner_(owner) {}
        void send(const SteeringCommand& command, Answer answer) override;

      private:
        SteeringController& owner_;
    };
    // The target's value and forcing as the newest frame shows them.
    bool previousOf(const SteeringCommand& command, QString& value, bool& forced) const;
    bool refuseInPlayback(const SteeringCommand& command, const Answer& answer);
    void sendRecorded(const SteeringCommand& command, int gesture, const Previous& previous,
                      Answer answer);
    bool topIsGesture(int gesture) const;
    void dispatch(const SteeringCommand& command, Answer answer);

    views::CommandSender& kernel_;
    QUndoStack& undo_;
    Unrecorded unrecorded_{*this};
    const views::FrameLayout* layout_ = nullptr;
    const views::SimulationFrame* frame_ = nullptr;
    QHash<QString, int> fieldIndex_;  // by path
    int lastGesture_ = 0;
    bool playing_ = false;
    QString playbackReason_;
};

}  // namespace leme::gui
