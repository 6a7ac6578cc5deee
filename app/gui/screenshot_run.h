#pragma once
// `leme SCENARIO --screenshot FILE --after SECONDS`: once the scenario is loaded, runs AFAP to the
// first instant at or after SECONDS, lets the window repaint (and the shown 3D docks render a
// fresh frame), grabs the whole window to FILE and quits (exit 0; 2 when the scenario does not load
// or the file cannot be written). With a session folder, the playback of its root node seeks to
// SECONDS instead of running.

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include "kernel/sim_time.h"

namespace leme::gui {

class MainWindow;

class ScreenshotRun : public QObject {
    Q_OBJECT
  public:
    ScreenshotRun(MainWindow& window, QString file, Nanoseconds after);

  private:
    void started(bool ok);
    void seekPlayback();
    void check();
    // A fresh frame from every shown 3D dock first (their copies are a second old at most).
    void refreshViews();
    void grab();

    MainWindow& window_;
    QString file_;
    Nanoseconds after_;
    bool grabbing_ = false;
    bool sought_ = false;
    int viewsPending_ = 0;
    QElapsedTimer sinceStart_;
};

}  // namespace leme::gui
