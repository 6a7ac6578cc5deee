#include "app/gui/views3d/views_3d_feeder.h"

#include <QRegularExpression>

#include "app/gui/frame_fields.h"
#include "kernel/calendar.h"
#include "kernel/field.h"
#include "models/environment/sidereal_time.h"
#include "views/3d/attitude_view.h"
#include "views/3d/orbit_view.h"
#include "views/3d/scene_change.h"

namespace leme::gui::views3d {

Views3DFeeder::Views3DFeeder(views::AttitudeView* attitude, views::OrbitView* orbit,
                             QObject* parent)
    : QObject(parent), attitude_(attitude), orbit_(orbit) {
    trailing_.setSingleShot(true);
    connect(&trailing_, &QTimer::timeout, this, &Views3DFeeder::feedLatest);
}

void Views3DFeeder::setLayout(const views::FrameLayout* layout, TaiNanoseconds epoch,
                              const LayoutStore& store) {
    layout_ = layout;
    epoch_ = epoch;
    trail_.clear();
    trailSinceFed_ = 0;
    lastTime_ = -1;
    attitudeField_ = sunField_ = determinedSunField_ = positionField_ = sunDirectionField_ =
        std::nullopt;
    panels_ = {};
    shadows_ = {};
    masks_ = {};
    inputs_.clear();
    if (!layout_) return;
    inputs_.resolve(*layout_, store);
    attitudeField_ = inputs_.field(QStringLiteral("attitude"));
    sunField_ = inputs_.field(QStringLiteral("sun_body"));
    determinedSunField_ = inputs_.field(QStringLiteral("determined_sun"));
    positionField_ = inputs_.field(QStringLiteral("position"));
    sunDirectionField_ = inputs_.field(QStringLiteral("sun_direction"));
    for (std::size_t i = 0; i < panels_.size(); ++i) {
        const QString wing = QStringLiteral("wing%1_").arg(i + 1);
        auto role = [&](const char* name) { return inputs_.field(wing + QLatin1String(name)); };
        panels_[i] = {role("angle"), role("offset"), role("width"), role("height"), role("side")};
    }
    for (std::size_t i = 0; i < shadows_.size() && i < inputs_.sensors().size(); ++i) {
        const ViewInputs::Sensor& sensor = inputs_.sensors()[i];
        shadows_[i] = sensor.shadow;
        for (std::size_t m = 0; m < 2; ++m) {
            masks_[i].box[m] = sensor.mask[m];
            masks_[i].enabled[m] = sensor.maskEnabled[m];
        }
    }
}

QVector3D Views3DFeeder::vector3(const views::SimulationFrame& frame, std::size_t field) const {
    return QVector3D(float(layout_->elementAsDouble(frame, field, 0)),
                     float(layout_->elementAsDouble(frame, field, 1)),
                     float(layout_->elementAsDouble(frame, field, 2)));
}

double Views3DFeeder::scalar(const views::SimulationFrame& frame, const Index& field) const {
    return field ? layout_->elementAsDouble(frame, *field, 0) : 0.0;
}

void Views3DFeeder::showFrame(const views::SimulationFrame& frame) {
    // Ten frames a second are enough to follow a run, and the views' render threads share the
    // CPU with the simulation (Mesa renders in software without a GPU). The newest frame in
    // between is kept and fed when the interval ends, so the views always end on the last one.
    if (fed_.isValid() && fed_.elapsed() < kFeedIntervalMs) {
        latest_ = frame;
        ++serial_;
        if (!trailing_.isActive()) {
            trailing_.start(static_cast<int>(kFeedIntervalMs - fed_.elapsed()) + 1);
        }
        return;
    }
    feed(frame);
}

void Views3DFeeder::feedLatest() { feed(latest_); }

void Views3DFeeder::refresh() {
    if (!layout_ || !layout_->holds(latest_)) return;
    attitudeSerial_ = orbitSerial_ = serial_ - 1;  // both are given the newest frame again
    feed(latest_);
}

void Views3DFeeder::feed(const views::SimulationFrame& frame) {
    trailing_.stop();
    fed_.restart();
    if (&frame != &latest_) {  // what a view opened later is given
        latest_ = frame;
        ++serial_;
    }
    if (!attitude_ || !orbit_ || !layout_ || !layout_->holds(frame)) return;
    growTrail(frame);
    // A closed view is not fed: it has no frame to draw.
    const bool attitudeShown = attitude_->isVisible();
    const bool orbitShown = orbit_->isVisible();
    if (!orbitShown) trailSinceFed_ = kMaxTrailPoints;  // the whole trail when it is shown again
    // Each view draws on its own thread; one busy with a frame is fed at the retry rather than
    // waited for, so the GUI thread never waits for Mesa.
    bool behind = false;
    const auto feedIfFree = [&](views::Scene3DWidget& view, std::uint64_t& viewSerial,
                                auto feedView) {
        if (viewSerial == serial_) return;
        const views::SceneChange change(view, std::try_to_lock);
        if (!change.owns()) {
            behind = true;
            return;
        }
        (this->*feedView)(frame);
        viewSerial = serial_;
    };
    if (attitudeShown) feedIfFree(*attitude_, attitudeSerial_, &Views3DFeeder::feedAttitude);
    if (orbitShown) feedIfFree(*orbit_, orbitSerial_, &Views3DFeeder::feedOrbit);
    if (behind) trailing_.start(kRetryMs);
}

void Views3DFeeder::feedAttitude(const views::SimulationFrame& frame) {
    if (attitudeField_) {
        const std::size_t q = *attitudeField_;
        attitude_->setAttitude(
            layout_->elementAsDouble(frame, q, 0), layout_->elementAsDouble(frame, q, 1),
            layout_->elementAsDouble(frame, q, 2), layout_->elementAsDouble(frame, q, 3));
    }
    if (sunField_) attitude_->setSunDirection(vector3(frame, *sunField_));
    if (determinedSunField_) attitude_->setDeterminedSun(vector3(frame, *determinedSunField_));
    for (std::size_t i = 0; i < panels_.size(); ++i) {
        const Panel& p = panels_[i];
        if (!p.angle || !p.offset || !p.width || !p.height) continue;
        const double side = p.side ? scalar(frame, p.side) : (i == 0 ? 1.0 : -1.0);
        attitude_->setPanel(i, scalar(frame, p.angle), scalar(frame, p.offset),
                            scalar(frame, p.width), scalar(frame, p.height), side < 0.0 ? -1 : 1);
    }
    for (std::size_t i = 0; i < shadows_.size(); ++i) {
        if (shadows_[i]) attitude_->setSensorShadowed(i, scalar(frame, shadows_[i]) != 0.0);
        for (std::size_t m = 0; m < 2; ++m) {
            const Index& box = masks_[i].box[m];
            if (!box) continue;
            const auto element = [&](std::size_t k) {
                return layout_->elementAsDouble(frame, *box, k);
            };
            const bool enabled =
                !masks_[i].enabled[m] || scalar(frame, masks_[i].enabled[m]) != 0.0;
            attitude_->setSensorMask(i, m, element(0), element(1), element(2), element(3), enabled);
        }
    }
}

void Views3DFeeder::growTrail(const views::SimulationFrame& frame) {
    if (!positionField_) return;
    const QVector3D position = vector3(frame, *positionField_);
    if (frame.simulationTime < lastTime_) trail_.clear();  // restored or branched back
    if (frame.simulationTime != lastTime_) {
        trail_.append(position);
        ++trailSinceFed_;
        if (trail_.size() > kMaxTrailPoints) trail_.remove(0, trail_.size() - kMaxTrailPoints);
    }
    lastTime_ = frame.simulationTime;
}

void Views3DFeeder::feedOrbit(const views::SimulationFrame& frame) {
    if (sunDirectionField_) orbit_->setSunDirection(vector3(frame, *sunDirectionField_));
    if (epoch_ != 0 || positionField_) {
        const double jd = julianDateUtc(epoch_ + frame.simulationTime);
        orbit_->setGmst(models::greenwichMeanSiderealTime(jd));
    }
    if (positionField_ && !trail_.isEmpty()) {
        // The line is rebuilt every few points, not at every frame (and at once when reopened).
        if (trailSinceFed_ > 0 && (trail_.size() < 16 || trailSinceFed_ >= 8)) {
            orbit_->setOrbit(trail_);
            trailSinceFed_ = 0;
        }
        orbit_->setSpacecraftPosition(trail_.back());
    }
}

}  // namespace leme::gui::views3d
