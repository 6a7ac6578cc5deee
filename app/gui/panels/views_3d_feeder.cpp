#include "app/gui/panels/views_3d_feeder.h"

#include <QRegularExpression>

#include "app/gui/panels/frame_fields.h"
#include "kernel/calendar.h"
#include "kernel/field.h"
#include "models/environment/sidereal_time.h"
#include "views/3d/attitude_view.h"
#include "views/3d/orbit_view.h"

namespace leme::gui::panels {

Views3DFeeder::Views3DFeeder(views::AttitudeView* attitude, views::OrbitView* orbit,
                             QObject* parent)
    : QObject(parent), attitude_(attitude), orbit_(orbit) {
    trailing_.setSingleShot(true);
    connect(&trailing_, &QTimer::timeout, this, &Views3DFeeder::feedLatest);
}

void Views3DFeeder::setLayout(const views::FrameLayout* layout, TaiNanoseconds epoch) {
    layout_ = layout;
    epoch_ = epoch;
    trail_.clear();
    lastTime_ = -1;
    attitudeField_ = sunField_ = determinedSunField_ = positionField_ = sunDirectionField_ =
        std::nullopt;
    panels_ = {};
    shadows_ = {};
    masks_ = {};
    if (!layout_) return;
    auto find = [this](const char* path, std::size_t minCount) -> Index {
        Index index = findFieldIndex(*layout_, path);
        if (index && layout_->field(*index).count() < minCount) return std::nullopt;
        return index;
    };
    attitudeField_ = find("SCDynamics.SCDyn_Y_Attitude_J", 4);
    sunField_ = find("Sun_J2BF.FrameRot_Y_Vector_B", 3);
    determinedSunField_ = find("SunDet.SunDet_Y_SunVector_B", 3);
    positionField_ = find("SCDynamics.SCDyn_Y_Position_J", 3);
    sunDirectionField_ = find("Sun.Sun_Y_Direction_J", 3);
    for (std::size_t i = 0; i < panels_.size(); ++i) {
        const std::string sag = "SAG" + std::to_string(i + 1) + ".SAG_Y_";
        panels_[i] = {find((sag + "Angle").c_str(), 1), find((sag + "Offset").c_str(), 1),
                      find((sag + "Width").c_str(), 1), find((sag + "Height").c_str(), 1),
                      find((sag + "Side").c_str(), 1)};
    }
    // "CSSAsbShadow/CSS3.CSS_Y_Shadow" (or a flat "CSS3.CSS_Y_Shadow"): sensor 3; likewise its
    // masks CSS_P_Mask1, CSS_P_Mask1Enabled, CSS_P_Mask2...
    static const QRegularExpression sensorPath(
        QStringLiteral("(?:^|/)CSS(\\d+)\\.CSS_(Y_Shadow|P_Mask([12])(Enabled)?)$"));
    for (std::size_t i = 0; i < layout_->fieldCount(); ++i) {
        const auto match = sensorPath.match(QString::fromStdString(layout_->field(i).path()));
        if (!match.hasMatch()) continue;
        const int n = match.captured(1).toInt();
        if (n < 1 || n > static_cast<int>(shadows_.size())) continue;
        const auto sensor = static_cast<std::size_t>(n - 1);
        if (match.captured(2) == QLatin1String("Y_Shadow")) {
            shadows_[sensor] = i;
            continue;
        }
        const auto mask = static_cast<std::size_t>(match.captured(3).toInt() - 1);
        if (!match.captured(4).isEmpty())
            masks_[sensor].enabled[mask] = i;
        else if (layout_->field(i).count() >= 4)
            masks_[sensor].box[mask] = i;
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
    // Qt 3D syncs its scene on the GUI thread and Mesa renders in software: feeding the views
    // ten times a second keeps an AFAP run's GUI responsive. The newest frame in between is
    // kept and fed when the interval ends, so the views always end on the last frame.
    if (fed_.isValid() && fed_.elapsed() < kFeedIntervalMs) {
        latest_ = frame;
        if (!trailing_.isActive()) {
            trailing_.start(static_cast<int>(kFeedIntervalMs - fed_.elapsed()) + 1);
        }
        return;
    }
    feed(frame);
}

void Views3DFeeder::feedLatest() { feed(latest_); }

void Views3DFeeder::feed(const views::SimulationFrame& frame) {
    trailing_.stop();
    fed_.restart();
    if (!attitude_ || !orbit_ || !layout_ || !layout_->holds(frame)) return;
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

    if (sunDirectionField_) orbit_->setSunDirection(vector3(frame, *sunDirectionField_));
    if (epoch_ != 0 || positionField_) {
        const double jd = julianDateUtc(epoch_ + frame.simulationTime);
        orbit_->setGmst(models::greenwichMeanSiderealTime(jd));
    }
    if (positionField_) {
        const QVector3D position = vector3(frame, *positionField_);
        if (frame.simulationTime < lastTime_) trail_.clear();  // restored or branched back
        if (frame.simulationTime != lastTime_) {
            trail_.append(position);
            if (trail_.size() > kMaxTrailPoints) trail_.remove(0, trail_.size() - kMaxTrailPoints);
            // The line is rebuilt every few points, not at every frame.
            if (trail_.size() < 16 || trail_.size() % 8 == 0) orbit_->setOrbit(trail_);
        }
        lastTime_ = frame.simulationTime;
        orbit_->setSpacecraftPosition(position);
    }
}

}  // namespace leme::gui::panels
