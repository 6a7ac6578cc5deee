#pragma once
// The Qt 3D attitude and orbit views as a workbench feature (issue 8): their docks, fed from the
// frames through the inputs the scenario's workbench.ini names (views_3d_feeder.h), the albedo
// layers, the "View inputs" panel that says which input is not fed and why, and the wings dragged
// in the attitude view sent through the one steering path.

#include "app/gui/workbench_feature.h"

namespace leme::views {
class AttitudeView;
class OrbitView;
}  // namespace leme::views

namespace leme::gui::views3d {

class AlbedoLayerSource;
class Views3DFeeder;
class ViewInputsPanel;

class Views3DFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit Views3DFeature(const WorkbenchContext& context);

    // Null without OpenGL (the docks then say so).
    views::AttitudeView* attitudeView() const { return attitude_; }
    views::OrbitView* orbitView() const { return orbit_; }
    Views3DFeeder* feeder() const { return feeder_; }
    AlbedoLayerSource* albedoSource() const { return albedoSource_; }
    ViewInputsPanel* viewInputs() const { return viewInputs_; }

    void opened() override;
    void closing() override;
    void frame(const views::SimulationFrame& frame) override;

  private:
    // A wing dimension dragged in the attitude view, sent as the model tree sends a set (so it
    // is journaled and undoable).
    void steerPanel(std::size_t panel, int dimension, double value);

    views::AttitudeView* attitude_ = nullptr;
    views::OrbitView* orbit_ = nullptr;
    Views3DFeeder* feeder_;
    AlbedoLayerSource* albedoSource_;
    ViewInputsPanel* viewInputs_;
};

}  // namespace leme::gui::views3d
