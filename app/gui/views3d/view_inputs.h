#pragma once
// Which fields feed the 3D views, by role ("attitude": the body's attitude quaternion, "wing1
// angle", ...). A scenario names them in its workbench.ini, section [views] (the user's layout
// first, as every layout key), and a role it does not name takes the baseline body's field. A
// role that does not resolve keeps its reason ("no field X", "X has 3 elements, 4 needed"),
// which the View inputs panel lists, so a view is never silently empty.
//
//   [views]
//   attitude=Body.Dyn_Y_Attitude_J
//   sensors=Body/Sensors/CSS        (a prefix: CSS1..CSS8 are <prefix>1 ... <prefix>8)

#include <QString>
#include <optional>
#include <vector>

#include "views/simulation_frame.h"

namespace leme::gui {
class LayoutStore;
}

namespace leme::gui::views3d {

struct ViewInput {
    QString role;         // the key under [views]
    QString description;  // for the panel
    QString path;         // the field (or, for "sensors", the prefix) the role resolved to
    std::optional<std::size_t> field;
    QString problem;  // why it did not resolve; empty when it did
};

class ViewInputs {
  public:
    static constexpr int kWings = 2;
    static constexpr int kSensors = 8;

    // Resolves every role against the scenario's fields; `store` may be closed (defaults only).
    void resolve(const views::FrameLayout& layout, const LayoutStore& store);
    void clear() { inputs_.clear(); }

    std::optional<std::size_t> field(const QString& role) const;
    const std::vector<ViewInput>& inputs() const { return inputs_; }
    // The sensors' fields: CSS<n>.CSS_Y_Shadow, CSS_P_Mask1/2 and their ...Enabled flags.
    struct Sensor {
        std::optional<std::size_t> shadow;
        std::optional<std::size_t> mask[2];
        std::optional<std::size_t> maskEnabled[2];
    };
    const std::vector<Sensor>& sensors() const { return sensors_; }

  private:
    std::vector<ViewInput> inputs_;
    std::vector<Sensor> sensors_;
};

}  // namespace leme::gui::views3d
