#pragma once

#include <QElapsedTimer>
#include <QTimer>
// Feeds the Qt 3D attitude and orbit views (issue 8) from the frames: the attitude, the simulated
// and determined Sun, the solar array wings, the sensor shadows and fixed masks; the orbit trail
// (accumulated frame by frame), the spacecraft, the Sun direction and the sidereal angle of the
// frame's epoch. Fields a scenario lacks are simply not fed, so the views keep their default scene.

#include <QList>
#include <QObject>
#include <QVector3D>
#include <array>
#include <cstdint>
#include <optional>

#include "app/gui/views3d/view_inputs.h"
#include "kernel/calendar.h"
#include "views/simulation_frame.h"

namespace leme::views {
class AttitudeView;
class OrbitView;
}  // namespace leme::views

namespace leme::gui {
class LayoutStore;
}

namespace leme::gui::views3d {

class Views3DFeeder : public QObject {
    Q_OBJECT
  public:
    static constexpr int kMaxTrailPoints = 20000;

    Views3DFeeder(views::AttitudeView* attitude, views::OrbitView* orbit,
                  QObject* parent = nullptr);

    // A new scenario (or none: `layout` null); the trail starts again. The fields come from the
    // scenario's [views] names (`store`, view_inputs.h), else the baseline's.
    void setLayout(const views::FrameLayout* layout, TaiNanoseconds epoch,
                   const LayoutStore& store);
    const ViewInputs& inputs() const { return inputs_; }
    void showFrame(const views::SimulationFrame& frame);

    int trailSize() const { return static_cast<int>(trail_.size()); }
    // A view still lacks the newest frame (it was drawing; it is given it at the retry).
    bool feeding() const { return trailing_.isActive(); }

    // Feeds the newest frame again (a view was opened while the run is held).
    void refresh();

  private:
    using Index = std::optional<std::size_t>;
    QVector3D vector3(const views::SimulationFrame& frame, std::size_t field) const;
    double scalar(const views::SimulationFrame& frame, const Index& field) const;

    views::AttitudeView* attitude_;
    views::OrbitView* orbit_;
    const views::FrameLayout* layout_ = nullptr;
    TaiNanoseconds epoch_ = 0;
    ViewInputs inputs_;
    Index attitudeField_, sunField_, determinedSunField_, positionField_, sunDirectionField_;
    struct Panel {
        Index angle, offset, width, height, side;
    };
    std::array<Panel, 2> panels_{};
    std::array<Index, 8> shadows_{};
    struct Masks {
        std::array<Index, 2> box, enabled;  // CSS_P_Mask1/2 (az min, max, el min, max), ...Enabled
    };
    std::array<Masks, 8> masks_{};
    QList<QVector3D> trail_;
    Nanoseconds lastTime_ = -1;
    qsizetype trailSinceFed_ = 0;  // trail points the orbit view has not been given
    void feed(const views::SimulationFrame& frame);
    void feedAttitude(const views::SimulationFrame& frame);
    // The trail grows at every feed, whether or not the orbit view is shown or fed.
    void growTrail(const views::SimulationFrame& frame);
    void feedOrbit(const views::SimulationFrame& frame);
    void feedLatest();
    // Which frame each view was last given: frames are counted as they come.
    std::uint64_t serial_ = 0, attitudeSerial_ = 0, orbitSerial_ = 0;
    QElapsedTimer fed_;
    QTimer trailing_;
    views::SimulationFrame latest_;
    static constexpr qint64 kFeedIntervalMs = 100;
    static constexpr int kRetryMs = 5;  // a view that was drawing a frame
};

}  // namespace leme::gui::views3d
