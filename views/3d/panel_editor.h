#pragma once
// Direct manipulation of the solar array wings (thesis 6.3.2, Fig 6.11): in edit mode each wing
// shows three green handles, on its inner edge (offset from the body), its outer edge (width)
// and its top edge (height). Dragging one moves it along its axis, snapped to a grid step the
// user chooses; the wing follows as a preview and the exact value is reported while dragging. On
// release edited() gives the new value; the owner turns it into steering commands, and the wing
// then shows the model's outputs again.

#include <QObject>
#include <QPointF>
#include <QVector3D>
#include <array>
#include <optional>

#include "views/3d/solar_panel_entity.h"

namespace Qt3DCore {
class QEntity;
class QTransform;
}  // namespace Qt3DCore

namespace leme::views {

class AttitudeView;

class PanelEditor : public QObject {
    Q_OBJECT
  public:
    enum class Dimension { Offset, Width, Height };
    static constexpr int kDimensionCount = 3;
    static constexpr double kPickRadius = 12.0;   // window pixels around a handle
    static constexpr double kMinimumSize = 0.05;  // m, width and height never go below
    static const QColor kHandleColour;

    PanelEditor(AttitudeView* view, Qt3DCore::QEntity* body);

    void setEnabled(bool enabled);
    bool enabled() const { return enabled_; }
    void setGridStep(double metres);
    double gridStep() const { return gridStep_; }
    // The handles follow the wings (body frame, as the wing is shown).
    void placeHandles();

    // Body-frame position of a handle and the axis it moves along.
    QVector3D handlePosition(std::size_t panel, Dimension dimension) const;
    QVector3D handleAxis(std::size_t panel, Dimension dimension) const;
    // Where a handle is in the 3D window, logical pixels.
    QPointF handleInWindow(std::size_t panel, Dimension dimension) const;
    // The value of `dimension` of `placement` for a handle moved to `body` (body frame), snapped.
    double valueAt(const PanelPlacement& placement, Dimension dimension,
                   const QVector3D& body) const;

    // Mouse input from the 3D window (logical pixels); true when the editor took the event.
    bool press(const QPointF& point);
    bool move(const QPointF& point);
    bool release(const QPointF& point);
    bool dragging() const { return drag_.has_value(); }

    static QString dimensionName(Dimension dimension);

  Q_SIGNALS:
    void dragged(std::size_t panel, leme::views::PanelEditor::Dimension dimension, double value);
    void edited(std::size_t panel, leme::views::PanelEditor::Dimension dimension, double value);

  private:
    struct Drag {
        std::size_t panel;
        Dimension dimension;
        PanelPlacement start;
        double value;
    };
    PanelPlacement withValue(PanelPlacement placement, Dimension dimension, double value) const;
    double dragValue(const QPointF& point) const;

    AttitudeView* view_;
    Qt3DCore::QEntity* root_;
    std::array<std::array<Qt3DCore::QTransform*, kDimensionCount>, 2> handles_{};
    bool enabled_ = false;
    double gridStep_ = 0.05;
    std::optional<Drag> drag_;
};

}  // namespace leme::views
