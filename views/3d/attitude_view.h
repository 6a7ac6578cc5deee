#pragma once
// The attitude view (thesis Fig 6.8): the spacecraft at the centre with the reference (J2000)
// frame as thin RGB lines and the body frame as RGB arrows; the platform and payload cubes, the two
// solar array wings at their angle with their normals, the eight CSS with their planes, numbers
// and fixed masks; the simulated Sun (orange) and the determined Sun (pink) from the body centre,
// and from every sensor a Sun line, dashed grey when that sensor is shadowed.
// Fed by plain setters, so it needs nothing from the kernel; units metres and radians.
// The toolbar adds the cameras (free, from a sensor, from the Sun: Fig 6.10), a body mesh read
// with Assimp in place of the cubes, and the edit mode for the wings' geometry (Fig 6.11).

#include <QFutureWatcher>
#include <QQuaternion>
#include <QVector3D>
#include <array>
#include <optional>

#include "views/3d/mesh_loader.h"
#include "views/3d/panel_editor.h"
#include "views/3d/scene_3d_widget.h"
#include "views/3d/solar_panel_entity.h"
#include "views/3d/spacecraft_body_layout.h"
#include "views/3d/sun_sensor_entity.h"

namespace Qt3DCore {
class QTransform;
}

namespace leme::views {

class ArrowEntity;
class TriangleMesh;

class AttitudeView : public Scene3DWidget {
    Q_OBJECT
  public:
    static constexpr std::size_t kSensorCount = body_layout::kSensorCount;
    static constexpr std::size_t kPanelCount = body_layout::kPanelCount;
    static const QColor kSimulatedSunColour;
    static const QColor kDeterminedSunColour;

    explicit AttitudeView(QWidget* parent = nullptr);

    // Body relative to J2000, x,y,z,w as SCDyn_Y_Attitude_J (v_J = q v_B q*).
    void setAttitude(double x, double y, double z, double w);
    // Direction to the Sun in the body frame (Sun_J2BF), any length; zero hides it.
    void setSunDirection(const QVector3D& sunBody);
    // The Sun direction the on-board software determined, body frame; zero hides it.
    void setDeterminedSun(const QVector3D& sunBody);
    // Wing `index` (0: SAG1, 1: SAG2), as the SAG_Y_Angle/Offset/Width/Height/Side outputs.
    void setPanel(std::size_t index, double angle, double offset, double width, double height,
                  int side);
    // CSS `index` (0: CSS1) shadowed by a panel or a mask (CSS_Y_Shadow).
    void setSensorShadowed(std::size_t index, bool shadowed);
    // Fixed mask `mask` (0 or 1) of CSS `sensor`: azimuth min, max, elevation min, max (rad).
    void setSensorMask(std::size_t sensor, std::size_t mask, double azimuthMin, double azimuthMax,
                       double elevationMin, double elevationMax, bool enabled);

    // Cameras: free (orbit/zoom/pan), at a sensor looking towards the Sun, or from the Sun
    // looking at the body; the tied ones follow the attitude and the Sun.
    enum class CameraMode { Free, Sensor, Sun };
    void setCameraMode(CameraMode mode, std::size_t sensor = 0);
    CameraMode cameraMode() const { return cameraMode_; }

    // Reads the mesh off the GUI thread and shows it in place of the two cubes; bodyMeshLoaded()
    // tells how it went. An empty path brings the cubes back.
    void loadBodyMesh(const QString& path, float scale, const QVector3D& offset);
    // Shows an already read mesh (false and the cubes kept when it holds an error).
    bool setBodyMesh(const MeshData& mesh);
    bool showsBodyMesh() const { return bodyMesh_ != nullptr; }
    QString bodyMeshError() const { return bodyMeshError_; }

    PanelEditor* panelEditor() const { return editor_; }
    void setEditMode(bool on);
    // The wing as the editor drags it, until the fed geometry of that dimension changes (the
    // model took the edit) or clearPanelPreview().
    void previewPanel(std::size_t index, const PanelPlacement& placement);
    void clearPanelPreview(std::size_t index);

    QQuaternion attitude() const { return attitude_; }
    QVector3D bodyToWorld(const QVector3D& body) const { return attitude_.rotatedVector(body); }
    const PanelPlacement& panel(std::size_t index) const;
    const SunSensorEntity& sensor(std::size_t index) const { return *sensors_[index]; }

  Q_SIGNALS:
    void bodyMeshLoaded(bool ok, const QString& message);
    // A wing dimension the user dragged to `value` (m) and let go.
    void panelEdited(std::size_t panel, leme::views::PanelEditor::Dimension dimension,
                     double value);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void buildReferenceAxes();
    void buildBody();
    void buildToolBar();
    void turnLabelsToCamera();
    void followCamera();
    void showDragged(std::size_t panel, PanelEditor::Dimension dimension, double value);
    void applyPanel(std::size_t index);

    QQuaternion attitude_;
    Qt3DCore::QEntity* body_;
    Qt3DCore::QTransform* bodyTransform_;
    std::array<SolarPanelEntity*, kPanelCount> panels_{};
    std::array<PanelPlacement, kPanelCount> fed_{};
    struct Preview {
        PanelPlacement placement;
        PanelEditor::Dimension dimension;
        double fedValue;  // the fed value when the edit was let go
    };
    std::array<std::optional<Preview>, kPanelCount> previews_{};
    std::array<SunSensorEntity*, kSensorCount> sensors_{};
    ArrowEntity* simulatedSun_;
    ArrowEntity* determinedSun_;
    QVector3D sunBody_{1.0f, 0.0f, 0.0f};
    std::array<Qt3DCore::QEntity*, 2> cubes_{};
    Qt3DCore::QEntity* bodyMesh_ = nullptr;
    QString bodyMeshError_;
    QFutureWatcher<MeshData> meshWatcher_;
    PanelEditor* editor_ = nullptr;
    CameraMode cameraMode_ = CameraMode::Free;
    std::size_t cameraSensor_ = 0;
};

}  // namespace leme::views
