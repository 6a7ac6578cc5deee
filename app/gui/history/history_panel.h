#pragma once
// The history tree and playback dock (thesis Figs 5.14, 5.15): the session's nodes with their
// spans drawn as bars on the simulation horizon; select a node to play back its composed
// history; playback forward and backward, frame steps, a horizon slider to jump, an acceleration
// slider with an edit field; "Branch here" creates a child node at the playback time and goes
// live; the node's title and note are edited below (a note is saved explicitly, and the window
// asks before quitting with a note unsaved).

#include <QWidget>

#include "kernel/sim_time.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QSlider;
class QToolButton;
class QTreeWidget;

namespace leme::gui {

class SessionController;
class SpanBarDelegate;

class HistoryPanel : public QWidget {
    Q_OBJECT
  public:
    explicit HistoryPanel(SessionController& controller, QWidget* parent = nullptr);

    bool hasUnsavedNote() const;
    void saveNote();
    // Test access to the controls.
    QTreeWidget* tree() const { return tree_; }
    QSlider* horizonSlider() const { return horizon_; }
    QDoubleSpinBox* factorEdit() const { return factorEdit_; }
    QPushButton* branchButton() const { return branch_; }
    QLineEdit* titleEdit() const { return title_; }
    QPlainTextEdit* noteEdit() const { return note_; }

  private:
    void rebuild();
    void showTime(Nanoseconds t);
    void refreshControls();
    void selectedChanged();
    void play(int direction);
    void setFactorFromSlider(int position);

    SessionController& controller_;
    SpanBarDelegate* bars_;
    QLabel* header_;
    QTreeWidget* tree_;
    QToolButton* toStart_;
    QToolButton* stepBack_;
    QToolButton* playBack_;
    QToolButton* pause_;
    QToolButton* playForward_;
    QToolButton* stepForward_;
    QToolButton* toEnd_;
    QLabel* time_;
    QSlider* horizon_;
    QSlider* factorSlider_;
    QDoubleSpinBox* factorEdit_;
    QPushButton* branch_;
    QLineEdit* title_;
    QPlainTextEdit* note_;
    QPushButton* saveNote_;
    QString noteNode_;     // the node whose note is in the editor
    QString noteSession_;  // and its session folder
    bool rebuilding_ = false;
    bool draggingHorizon_ = false;
};

}  // namespace leme::gui
