#pragma once

// A label for a value shown at the frame rate (a vector's components, the simulation time).
// Every new text of a QLabel asks its window to lay out again, as its size hint may have
// changed, and each layout asks its parent's in turn, up to the main window and all its docks:
// at 60 frames a second that relayout cost more than the frame's painting. A readout label keeps
// a fixed size that only grows, so a new text lays anything out only when it is wider (or
// taller) than every text before it.

#include <QLabel>

namespace leme::widgets {

class ReadoutLabel : public QLabel {
    Q_OBJECT
  public:
    explicit ReadoutLabel(QWidget* parent = nullptr);

    // Shows `text`; the label grows if it does not fit, and never shrinks.
    void setReadout(const QString& text);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void fitText();

    QSize fitted_;  // the fixed size so far: the largest size hint seen
};

}  // namespace leme::widgets
