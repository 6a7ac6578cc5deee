#include "app/gui/screenshot_run.h"

#include <QApplication>
#include <QPixmap>
#include <QTimer>
#include <iostream>
#include <memory>

#include "app/gui/history/session_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/simulation_worker.h"
#include "app/gui/views3d/view_3d_holder.h"

namespace leme::gui {

namespace {
constexpr int kExitError = 2;
constexpr qint64 kGiveUpMs = 10 * 60 * 1000;  // a run that cannot reach the time still ends
constexpr int kRepaintMs = 300;
constexpr int kViewsGiveUpMs = 10000;
constexpr int kFreshFrames = 3;
}  // namespace

ScreenshotRun::ScreenshotRun(MainWindow& window, QString file, Nanoseconds after)
    : QObject(&window), window_(window), file_(std::move(file)), after_(after) {
    connect(&window_, &MainWindow::scenarioLoaded, this, &ScreenshotRun::started);
}

void ScreenshotRun::started(bool ok) {
    if (!ok) {
        QApplication::exit(kExitError);
        return;
    }
    sinceStart_.start();
    SessionController* sessions = window_.sessions();
    if (MainWindow::isSessionFolder(sessions->directory()) &&
        sessions->mode() != SessionController::Mode::Recording) {
        // A session: its root node is being loaded for playback; seek once it is.
        connect(sessions, &SessionController::changed, this, &ScreenshotRun::seekPlayback);
        seekPlayback();
    } else {
        SimulationWorker* worker = window_.worker();
        worker->setSpeed(Speed{});
        if (after_ > 0) worker->runUntil(after_);
    }
    auto* poll = new QTimer(this);
    connect(poll, &QTimer::timeout, this, &ScreenshotRun::check);
    poll->start(50);
}

void ScreenshotRun::seekPlayback() {
    SessionController* sessions = window_.sessions();
    if (sought_ || sessions->mode() != SessionController::Mode::Playback) return;
    sought_ = true;
    sessions->seek(after_);
}

void ScreenshotRun::check() {
    if (grabbing_) return;
    SimulationWorker* worker = window_.worker();
    const bool reached =
        worker->frame().simulationTime >= after_ && worker->state() != SimulatorState::Executing;
    const bool stuck = worker->state() != SimulatorState::Executing && sinceStart_.elapsed() > 3000;
    if (!reached && !stuck && sinceStart_.elapsed() < kGiveUpMs) return;
    if (!reached) {
        std::cerr << "leme: the run stopped at t=" << formatSeconds(worker->frame().simulationTime)
                  << " s before " << formatSeconds(after_) << " s; grabbing anyway\n";
    }
    grabbing_ = true;
    QTimer::singleShot(kRepaintMs, this, &ScreenshotRun::refreshViews);
}

void ScreenshotRun::refreshViews() {
    for (views3d::View3DHolder* holder : window_.findChildren<views3d::View3DHolder*>()) {
        if (!holder->isVisible()) continue;
        ++viewsPending_;
        // A few frames, as tests/views3d does: the first ones may lack meshes and textures.
        auto left = std::make_shared<int>(kFreshFrames);
        connect(holder, &views3d::View3DHolder::frameCaptured, this, [this, holder, left] {
            if (--*left > 0) {
                holder->captureNow();
                return;
            }
            disconnect(holder, &views3d::View3DHolder::frameCaptured, this, nullptr);
            if (--viewsPending_ == 0) QTimer::singleShot(kRepaintMs, this, &ScreenshotRun::grab);
        });
        holder->captureNow();
    }
    if (viewsPending_ == 0) {
        grab();
        return;
    }
    // Software GL may be slow, but the screenshot is taken in any case.
    QTimer::singleShot(kViewsGiveUpMs, this, [this] {
        if (viewsPending_ > 0) grab();
    });
}

void ScreenshotRun::grab() {
    const QPixmap shot = window_.grab();
    if (!shot.save(file_)) {
        std::cerr << "leme: cannot write " << file_.toStdString() << '\n';
        QApplication::exit(kExitError);
        return;
    }
    QApplication::exit(0);
}

}  // namespace leme::gui
