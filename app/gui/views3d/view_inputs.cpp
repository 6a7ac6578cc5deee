#include "app/gui/views3d/view_inputs.h"

#include <QCoreApplication>

#include "app/gui/frame_fields.h"
#include "app/gui/layout_store.h"
#include "kernel/field.h"

namespace leme::gui::views3d {

namespace {

struct Role {
    const char* key;
    const char* description;
    const char* baseline;  // the baseline body's field
    std::size_t elements;  // at least
};

// The roles and the baseline's names for them (scenarios/baseline/scenario.leme).
const std::vector<Role>& roles() {
    static const std::vector<Role> list = {
        {"attitude", QT_TRANSLATE_NOOP("ViewInputs", "attitude quaternion, J2000 to body"),
         "SCDynamics.SCDyn_Y_Attitude_J", 4},
        {"sun_body", QT_TRANSLATE_NOOP("ViewInputs", "Sun direction, body frame"),
         "Sun_J2BF.FrameRot_Y_Vector_B", 3},
        {"determined_sun", QT_TRANSLATE_NOOP("ViewInputs", "determined Sun direction, body frame"),
         "SunDet.SunDet_Y_SunVector_B", 3},
        {"position", QT_TRANSLATE_NOOP("ViewInputs", "spacecraft position, J2000"),
         "SCDynamics.SCDyn_Y_Position_J", 3},
        {"sun_direction", QT_TRANSLATE_NOOP("ViewInputs", "Sun direction, J2000"),
         "Sun.Sun_Y_Direction_J", 3},
        {"wing1_angle", QT_TRANSLATE_NOOP("ViewInputs", "wing 1 angle"), "SAG1.SAG_Y_Angle", 1},
        {"wing1_offset", QT_TRANSLATE_NOOP("ViewInputs", "wing 1 offset"), "SAG1.SAG_Y_Offset", 1},
        {"wing1_width", QT_TRANSLATE_NOOP("ViewInputs", "wing 1 width"), "SAG1.SAG_Y_Width", 1},
        {"wing1_height", QT_TRANSLATE_NOOP("ViewInputs", "wing 1 height"), "SAG1.SAG_Y_Height", 1},
        {"wing1_side", QT_TRANSLATE_NOOP("ViewInputs", "wing 1 side"), "SAG1.SAG_Y_Side", 1},
        {"wing2_angle", QT_TRANSLATE_NOOP("ViewInputs", "wing 2 angle"), "SAG2.SAG_Y_Angle", 1},
        {"wing2_offset", QT_TRANSLATE_NOOP("ViewInputs", "wing 2 offset"), "SAG2.SAG_Y_Offset", 1},
        {"wing2_width", QT_TRANSLATE_NOOP("ViewInputs", "wing 2 width"), "SAG2.SAG_Y_Width", 1},
        {"wing2_height", QT_TRANSLATE_NOOP("ViewInputs", "wing 2 height"), "SAG2.SAG_Y_Height", 1},
        {"wing2_side", QT_TRANSLATE_NOOP("ViewInputs", "wing 2 side"), "SAG2.SAG_Y_Side", 1},
    };
    return list;
}

// The role descriptions, marked with QT_TRANSLATE_NOOP above, in the same context.
QString translated(const char* text) { return QCoreApplication::translate("ViewInputs", text); }

}  // namespace

void ViewInputs::resolve(const views::FrameLayout& layout, const LayoutStore& store) {
    inputs_.clear();
    auto named = [&store](const char* key, const char* fallback) {
        const QVariant v = store.isOpen()
                               ? store.value(QStringLiteral("views/") + QLatin1String(key))
                               : QVariant();
        return v.isValid() && !v.toString().isEmpty() ? v.toString() : QLatin1String(fallback);
    };
    for (const Role& role : roles()) {
        ViewInput input{QLatin1String(role.key),
                        translated(role.description),
                        named(role.key, role.baseline),
                        std::nullopt,
                        {}};
        const auto index = findFieldIndex(layout, input.path.toStdString());
        if (!index) {
            input.problem =
                QCoreApplication::translate("ViewInputs", "no field %1").arg(input.path);
        } else if (layout.field(*index).count() < role.elements) {
            input.problem =
                QCoreApplication::translate("ViewInputs", "%1 has %2 elements, %3 needed")
                    .arg(input.path)
                    .arg(layout.field(*index).count())
                    .arg(role.elements);
        } else {
            input.field = index;
        }
        inputs_.push_back(input);
    }

    // The sensors: <prefix><n>.CSS_Y_Shadow and their masks, n = 1..8.
    ViewInput sensors{
        QStringLiteral("sensors"),
        QCoreApplication::translate("ViewInputs", "coarse Sun sensors (prefix of CSS1..CSS8)"),
        named("sensors", "CSSAsbShadow/CSS"),
        std::nullopt,
        {}};
    sensors_.assign(kSensors, {});
    std::optional<std::size_t> first;
    for (int n = 1; n <= kSensors; ++n) {
        const std::string base = sensors.path.toStdString() + std::to_string(n) + ".CSS_";
        Sensor& s = sensors_[std::size_t(n - 1)];
        s.shadow = findFieldIndex(layout, base + "Y_Shadow");
        for (int m = 0; m < 2; ++m) {
            const std::string mask = base + "P_Mask" + std::to_string(m + 1);
            const auto box = findFieldIndex(layout, mask);
            if (box && layout.field(*box).count() >= 4) s.mask[m] = box;
            s.maskEnabled[m] = findFieldIndex(layout, mask + "Enabled");
        }
        if (s.shadow && !first) first = s.shadow;
    }
    sensors.field = first;
    if (!first)
        sensors.problem = QCoreApplication::translate("ViewInputs", "no field %1")
                              .arg(sensors.path + QStringLiteral("1.CSS_Y_Shadow"));
    inputs_.push_back(sensors);
}

std::optional<std::size_t> ViewInputs::field(const QString& role) const {
    for (const ViewInput& input : inputs_) {
        if (input.role == role) return input.field;
    }
    return std::nullopt;
}

}  // namespace leme::gui::views3d
