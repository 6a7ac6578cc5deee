#include "app/gui/simulation_status.h"

#include <QHBoxLayout>

namespace leme::gui {

namespace {

QString stateText(SimulatorState state) {
    switch (state) {
        case SimulatorState::Building:
            return SimulationStatus::tr("no scenario");
        case SimulatorState::Connecting:
        case SimulatorState::Initialising:
            return SimulationStatus::tr("loading");
        case SimulatorState::Standby:
            return SimulationStatus::tr("held");
        case SimulatorState::Executing:
            return SimulationStatus::tr("running");
        case SimulatorState::Storing:
            return SimulationStatus::tr("storing");
        case SimulatorState::Restoring:
            return SimulationStatus::tr("restoring");
        case SimulatorState::Exiting:
            return SimulationStatus::tr("exited");
    }
    return {};
}

QString speedText(const Speed& speed) {
    switch (speed.mode) {
        case SpeedMode::Afap:
            return SimulationStatus::tr("as fast as possible");
        case SpeedMode::RealTime:
            return SimulationStatus::tr("real time");
        case SpeedMode::Accelerated:
            return SimulationStatus::tr("accelerated ×%1").arg(speed.factor, 0, 'g', 4);
    }
    return {};
}

widgets::ReadoutLabel* addLabel(QHBoxLayout* layout, QWidget* parent, const QString& toolTip) {
    auto* label = new widgets::ReadoutLabel(parent);
    label->setToolTip(toolTip);
    label->setFrameShape(QFrame::StyledPanel);
    label->setContentsMargins(4, 0, 4, 0);
    layout->addWidget(label);
    return label;
}

}  // namespace

SimulationStatus::SimulationStatus(QWidget* parent) : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    time_ = addLabel(layout, this, tr("Simulation time, and the epoch time in UTC"));
    mode_ = addLabel(layout, this, tr("What the simulation is doing, and its pace"));
    speed_ = addLabel(layout, this, tr("Speed achieved over the last second"));
    overruns_ = addLabel(layout, this, tr("Instants that started late in real time"));
    wall_.start();
    reset();
}

void SimulationStatus::reset() {
    samples_.clear();
    achieved_ = 0.0;
    time_->setReadout(tr("t = — s"));
    mode_->setReadout(stateText(SimulatorState::Building));
    speed_->setReadout(tr("× —"));
    overruns_->setReadout(tr("overruns: 0"));
}

void SimulationStatus::showFrame(const views::SimulationFrame& frame, TaiNanoseconds epoch) {
    time_->setReadout(tr("t = %1 s  |  %2")
                          .arg(QString::fromStdString(formatSeconds(frame.simulationTime)),
                               QString::fromStdString(formatUtc(epoch + frame.simulationTime))));
    overruns_->setReadout(tr("overruns: %1").arg(frame.overruns));

    const qint64 now = wall_.elapsed();
    samples_.push_back({now, frame.simulationTime});
    while (samples_.size() > 2 && now - samples_.front().wallMs > 1000) samples_.pop_front();
    const Sample& first = samples_.front();
    const qint64 wallSpan = now - first.wallMs;
    if (wallSpan > 0) {
        achieved_ = nanosecondsToSeconds(frame.simulationTime - first.simulation) /
                    (static_cast<double>(wallSpan) / 1000.0);
    }
    speed_->setReadout(tr("× %1 real time").arg(achieved_, 0, 'f', achieved_ < 10 ? 2 : 0));
}

void SimulationStatus::showState(SimulatorState state, const Speed& speed) {
    mode_->setReadout(stateText(state) + QStringLiteral(" · ") + speedText(speed));
    if (state != SimulatorState::Executing) {
        // Held: nothing advances, so the achieved speed is zero from now on.
        samples_.clear();
        achieved_ = 0.0;
        speed_->setReadout(tr("× 0 real time"));
    }
}

}  // namespace leme::gui
