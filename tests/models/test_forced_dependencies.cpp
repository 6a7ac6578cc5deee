// Issue 13, "forcing is what every reader sees" (thesis Fig 5.9: a forced output keeps the
// model's actual value in memory, and every reader sees the forced value). On the baseline, for
// every output field (strings aside), one at a time: force it to another valid value, step once,
// and check that
//   (1) every output its model, its parent or its children declare as computed from it
//       (Simulator::directDependents) moved from the unforced step, so a model that derives B
//       from its own output A reads A as readers see it;
//   (2) every input a link from it writes holds exactly the forced bytes.
// Then three focused cases with physical values: a forced Sun position, a forced eclipse status
// in the umbra, a forced sensor current inside the CSS assembly.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "kernel/literal.h"
#include "kernel/persist.h"
#include "models/environment/astro_constants.h"
#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

namespace {

using Bytes = std::vector<std::byte>;

Bytes effectiveBytes(const Field& f) {
    return Bytes(f.effectiveData(), f.effectiveData() + f.byteSize());
}

Bytes stateOf(const Simulator& sim) {
    StateWriter w;
    sim.storeState(w);
    return w.bytes();
}

void restore(Simulator& sim, const Bytes& state) {
    const Result r = sim.restoreState(state.data(), state.size());
    ASSERT_TRUE(r) << r.message;
}

std::map<const Field*, Bytes> everyField(const Simulator& sim) {
    std::map<const Field*, Bytes> out;
    for (const Field* f : sim.fields()) out[f] = effectiveBytes(*f);
    return out;
}

std::string textOf(const Field& f, const Bytes& bytes) {
    if (f.elementKind() == ElementKind::Text) return "(text)";
    std::ostringstream s;
    const std::size_t size = elementSize(f.elementKind());
    if (f.count() > 1) s << '[';
    for (std::size_t i = 0; i < f.count(); ++i) {
        const std::byte* p = bytes.data() + i * size;
        if (i > 0) s << ',';
        switch (f.elementKind()) {
            case ElementKind::Bool: {
                bool b;
                std::memcpy(&b, p, sizeof b);
                s << (b ? "true" : "false");
                break;
            }
            case ElementKind::Int32: {
                std::int32_t v;
                std::memcpy(&v, p, sizeof v);
                s << v;
                break;
            }
            case ElementKind::Int64: {
                std::int64_t v;
                std::memcpy(&v, p, sizeof v);
                s << v;
                break;
            }
            case ElementKind::Double: {
                double v;
                std::memcpy(&v, p, sizeof v);
                s << formatDouble(v);
                break;
            }
            case ElementKind::Text:
                break;
        }
    }
    if (f.count() > 1) s << ']';
    return s.str();
}

std::vector<double> doubles(const Field& f) {
    std::vector<double> v(f.count());
    for (std::size_t i = 0; i < f.count(); ++i) v[i] = f.elementAsDouble(i);
    return v;
}

std::string listText(const std::vector<double>& values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) {
        text += (i > 0 ? "," : "") + formatDouble(values[i]);
    }
    return text + "]";
}

bool inRange(double v, const FieldMeta& m) { return std::isfinite(v) && v >= m.min && v <= m.max; }

// Another double inside the field's range: scaled, else the middle or an end of the range.
double otherDouble(double v, const FieldMeta& m) {
    const double candidates[] = {v != 0.0 ? 1.25 * v : 0.5, 0.75 * v, 0.5 * (m.min + m.max), m.min,
                                 m.max};
    for (double c : candidates) {
        if (c != v && inRange(c, m)) return c;
    }
    return v;
}

bool withinRange(const Eigen::Vector3d& v, const FieldMeta& m) {
    return inRange(v.x(), m) && inRange(v.y(), m) && inRange(v.z(), m);
}

// A vector turned a right angle: a unit vector stays unit, any other one also grows by half, so
// what follows from its direction or its length moves.
Eigen::Vector3d otherVector(const Eigen::Vector3d& v) {
    const double norm = v.norm();
    if (norm == 0.0) return {0.6, 0.0, 0.8};
    Eigen::Index smallest;
    v.cwiseAbs().minCoeff(&smallest);
    const Eigen::Vector3d turned = Eigen::Vector3d::Unit(smallest).cross(v).normalized() * norm;
    return std::abs(norm - 1.0) < 1e-6 ? turned : 1.5 * turned;
}

// A distinct valid value for the field, as a literal (the rules of the issue: bool negated, enum
// another name, int + 1 inside its range, double moved inside its range, a vector turned, a
// quaternion turned into another unit quaternion, every element of an array moved).
std::string otherValue(const Field& f) {
    const FieldMeta& m = f.meta();
    const std::vector<double> v = doubles(f);
    switch (f.type()) {
        case FieldType::Bool:
            return v[0] != 0.0 ? "false" : "true";
        case FieldType::Enum: {
            const auto n = static_cast<std::int64_t>(m.enumNames.size());
            return m.enumNames[static_cast<std::size_t>((static_cast<std::int64_t>(v[0]) + 1) % n)];
        }
        case FieldType::Int32:
        case FieldType::Int64: {
            const auto i = static_cast<std::int64_t>(v[0]);
            return std::to_string(static_cast<double>(i + 1) <= m.max ? i + 1 : i - 1);
        }
        case FieldType::Double:
            return formatDouble(otherDouble(v[0], m));
        case FieldType::Vector3: {
            const Eigen::Vector3d turned = otherVector({v[0], v[1], v[2]});
            if (withinRange(turned, m)) return listText({turned.x(), turned.y(), turned.z()});
            return listText({otherDouble(v[0], m), otherDouble(v[1], m), otherDouble(v[2], m)});
        }
        case FieldType::Quaternion: {
            const Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
            const Eigen::Quaterniond turn(
                Eigen::AngleAxisd(models::kPi / 2, Eigen::Vector3d(1, 2, 3).normalized()));
            const Eigen::Quaterniond other = q.norm() > 0.0 ? (q.normalized() * turn).normalized()
                                                            : Eigen::Quaterniond::Identity();
            return listText({other.x(), other.y(), other.z(), other.w()});
        }
        case FieldType::DoubleArray: {
            std::vector<double> moved(v.size());
            for (std::size_t i = 0; i < v.size(); ++i) moved[i] = otherDouble(v[i], m);
            return listText(moved);
        }
        case FieldType::String:
            break;
    }
    return "";
}

std::string ownerOf(const Field& f) { return f.path().substr(0, f.path().rfind('.')); }

// Parent or child of each other, or the same model: where a model declares dependencies.
bool related(const std::string& a, const std::string& b) {
    auto under = [](const std::string& child, const std::string& parent) {
        return child.size() > parent.size() && child.compare(0, parent.size(), parent) == 0 &&
               child[parent.size()] == '/' &&
               child.find('/', parent.size() + 1) == std::string::npos;
    };
    return a == b || under(a, b) || under(b, a);
}

// The baseline, run once, with the states the cases start from. Each state is taken one tenth
// of a second before a whole second, so the step that follows runs every task, the 1 Hz FDIR
// included.
struct Baseline {
    std::unique_ptr<Simulator> sim;
    Bytes sunlit;    // 599.9 s: lit, several CSS see the Sun
    Bytes penumbra;  // the step after it is in the Earth's penumbra
    Bytes umbra;     // the step after it is in the umbra
};

Baseline& baseline() {
    static Baseline b = [] {
        Baseline out;
        out.sim = loadScenarioFolder("scenarios/baseline");
        if (!out.sim) return out;
        Simulator& sim = *out.sim;
        EXPECT_TRUE(sim.run(seconds(599.9)));
        out.sunlit = stateOf(sim);
        // The first state whose next step shows `condition`, searched a second at a time.
        auto find = [&sim](int from, const std::function<bool()>& condition) {
            for (int k = from; k < 6000; ++k) {
                EXPECT_TRUE(sim.run(seconds(k - 0.1)));
                Bytes candidate = stateOf(sim);
                EXPECT_TRUE(sim.step());
                if (condition()) return candidate;
            }
            ADD_FAILURE() << "condition not met in the first orbit";
            return Bytes{};
        };
        out.penumbra = find(601, [&] { return value(sim, "Eclipse.Eclipse_Y_Penumbra") != 0; });
        out.umbra = find(static_cast<int>(sim.simulationTime() / 1'000'000'000) + 1,
                         [&] { return value(sim, "Eclipse.Eclipse_Y_Status") != 0; });
        return out;
    }();
    return b;
}

enum class Start { Sunlit, Penumbra };

// Cases that need another forced value, a context or another start than the rule gives. A
// dependent that can move only from some state of the model gets that state here, with why.
struct Special {
    std::string value;                                       // empty: the rule's value
    std::vector<std::pair<std::string, std::string>> setup;  // forced first, in both runs
    Start start = Start::Sunlit;
};

const std::map<std::string, Special>& specials() {
    static const std::map<std::string, Special> table = {
        // Penumbra is true only in a partial shadow: where lit, either forced status leaves it
        // false, so this case starts in the penumbra (forced true: umbra, penumbra false).
        {"Eclipse.Eclipse_Y_Status", {.start = Start::Penumbra}},
        // The wing's side is +1 or -1 (the CSS assembly's input takes only those).
        {"SAG1.SAG_Y_Side", {.value = "-1"}},
        {"SAG2.SAG_Y_Side", {.value = "1"}},
        // The fault tree takes the STR while it is healthy: the MGM's and the CSS's faults show
        // only in TRIAD, the gyro's only in GYRO.
        {"FDIR.FDIR_Y_MGMFault", {.setup = {{"FDIR.FDIR_Y_STRFault", "true"}}}},
        {"FDIR.FDIR_Y_CSSFault", {.setup = {{"FDIR.FDIR_Y_STRFault", "true"}}}},
        {"FDIR.FDIR_Y_GyroFault",
         {.setup = {{"FDIR.FDIR_Y_STRFault", "true"}, {"FDIR.FDIR_Y_MGMFault", "true"}}}},
        // The top event of the fault tree is the mode NONE, not any other mode.
        {"FDIR.FDIR_Y_AttDetMode", {.value = "NONE"}},
    };
    return table;
}

// One tenth of a second from `start`, with the setup forced; every field's bytes after it.
std::map<const Field*, Bytes> stepFrom(Simulator& sim, const Bytes& start, const Special& special) {
    restore(sim, start);
    for (const auto& [p, v] : special.setup) forceField(sim, p, v);
    EXPECT_TRUE(sim.step());
    return everyField(sim);
}

}  // namespace

TEST(ForcedDependencies, EveryOutputForcedMovesWhatIsDeclaredAndWhatIsLinked) {
    Baseline& b = baseline();
    ASSERT_TRUE(b.sim);
    Simulator& sim = *b.sim;
    const Special plain;
    const auto reference = stepFrom(sim, b.sunlit, plain);
    ASSERT_EQ(stepFrom(sim, b.sunlit, plain), reference) << "the unforced step is not repeatable";
    ASSERT_EQ(value(sim, "Eclipse.Eclipse_Y_ShadowFraction"), 0.0) << "600 s should be lit";

    std::size_t cases = 0, dependents = 0, links = 0;
    for (const Field* field : sim.fields()) {
        if (field->meta().kind != FieldKind::Output || field->type() == FieldType::String) continue;
        const std::string& path = field->path();
        const auto found = specials().find(path);
        const Special& special = found != specials().end() ? found->second : plain;
        const Bytes& start = special.start == Start::Penumbra ? b.penumbra : b.sunlit;
        const auto before = special.setup.empty() && special.start == Start::Sunlit
                                ? reference
                                : stepFrom(sim, start, special);

        restore(sim, start);
        for (const auto& [p, v] : special.setup) forceField(sim, p, v);
        const std::string forced = special.value.empty() ? otherValue(*field) : special.value;
        const Result r = steer(sim, SteeringAction::Force, path, forced);
        if (!r) {
            ADD_FAILURE() << path << ": force " << forced << " refused: " << r.message;
            continue;
        }
        ASSERT_TRUE(sim.step());
        ++cases;

        // (1) What the models declare as computed from it moved.
        for (const Field* d : sim.directDependents(*field)) {
            if (d->meta().kind != FieldKind::Output || !related(ownerOf(*d), ownerOf(*field))) {
                continue;
            }
            if (d->anyForced()) continue;  // a forced dependent shows its forced value
            ++dependents;
            const Bytes now = effectiveBytes(*d);
            if (now == before.at(d)) {
                ADD_FAILURE() << path << " forced to " << forced << ": its dependent " << d->path()
                              << " did not move (unforced step " << textOf(*d, before.at(d))
                              << ", forced step " << textOf(*d, now) << ")";
            }
        }
        // (2) Every input linked from it holds exactly what the field shows.
        const Bytes shown = effectiveBytes(*field);
        const std::size_t size = elementSize(field->elementKind());
        for (const FieldLink& link : sim.links()) {
            if (link.source != field) continue;
            const std::size_t n = link.wholeField() ? field->count() : link.count;
            for (std::size_t i = 0; i < n; ++i) {
                if (link.destination->isForced(link.destinationElement + i)) continue;
                ++links;
                const std::byte* want = shown.data() + (link.sourceElement + i) * size;
                const std::byte* got =
                    link.destination->data() + (link.destinationElement + i) * size;
                EXPECT_EQ(std::memcmp(want, got, size), 0)
                    << path << " forced to " << forced << ": " << link.text() << " element " << i
                    << " holds " << link.destination->elementText(link.destinationElement + i)
                    << ", the field shows " << field->elementText(link.sourceElement + i);
            }
        }
    }
    // Not vacuous: the baseline has well over a hundred outputs and dozens of declarations.
    EXPECT_GT(cases, 100U);
    EXPECT_GT(dependents, 30U);
    EXPECT_GT(links, 100U);
    std::cout << "forced " << cases << " outputs; " << dependents << " declared dependents and "
              << links << " linked elements checked\n";
}

double doubleAt(const Bytes& bytes, std::size_t element) {
    double v;
    std::memcpy(&v, bytes.data() + element * sizeof v, sizeof v);
    return v;
}

Eigen::Vector3d vectorOf(const Simulator& sim, const std::string& path) {
    return {value(sim, path, 0), value(sim, path, 1), value(sim, path, 2)};
}

// The Sun forced onto J2000 +Y at 600 s. The controller has the body nadir-pointing by then
// (+Z down, +Y along minus the orbit normal), so J2000 +Y is mostly body +Y: the four +Y sensors
// see it, the -Y ones do not, and the wings, turned to the true Sun in the body XZ plane, face
// away from it until the drive turns them.
TEST(ForcedDependencies, SunForcedOntoJ2000YLightsThePlusYSensorsAndTurnsTheWings) {
    Baseline& b = baseline();
    ASSERT_TRUE(b.sim);
    Simulator& sim = *b.sim;
    restore(sim, b.sunlit);
    ASSERT_TRUE(sim.step());
    const double commandedBefore = value(sim, "BaptaController.Bapta_Y_CommandedAngle");
    ASSERT_TRUE(sim.step());
    const double wingUnforced = value(sim, "SAG1.SAG_Y_Angle");

    restore(sim, b.sunlit);
    forceField(sim, "Sun.Sun_Y_Position_J", "[0,1.496e11,0]");
    ASSERT_TRUE(sim.step());
    EXPECT_EQ(vectorOf(sim, "Sun.Sun_Y_Direction_J"), Eigen::Vector3d(0, 1, 0));
    EXPECT_EQ(value(sim, "Sun.Sun_Y_Distance"), 1.496e11);
    EXPECT_NEAR(value(sim, "Sun.Sun_Y_DistanceAu"), 1.496e11 / models::kAstronomicalUnit, 1e-15);
    EXPECT_EQ(value(sim, "Eclipse.Eclipse_Y_Status"), 0.0);  // lit by the moved Sun too

    // The body-frame Sun follows: q^-1 (0, 1, 0) for this step's attitude.
    const std::string q = "SCDynamics.SCDyn_Y_Attitude_J";
    const Eigen::Quaterniond attitude =
        Eigen::Quaterniond(value(sim, q, 3), value(sim, q, 0), value(sim, q, 1), value(sim, q, 2))
            .normalized();
    const Eigen::Vector3d sunB = attitude.conjugate() * Eigen::Vector3d::UnitY();
    EXPECT_LT((vectorOf(sim, "Sun_J2BF.FrameRot_Y_Vector_B") - sunB).norm(), 1e-15);
    ASSERT_GT(sunB.y(), 0.9);  // nadir-pointing: J2000 +Y is nearly body +Y

    // Each sensor: the direct Sun is cos(incidence) * E * I_max / E_ref on top of its albedo.
    // No wing shadows a +Y sensor: the wings lie in a plane through body Y turned ~136 deg,
    // which the rays from CSS1 and CSS2 cross behind the sensor, and those from CSS5 and CSS6
    // at y = 0.52 m and 2.3 m, outside the wing's span of 0.7 m to 1.7 m.
    const double irradiance = value(sim, "SunIrradiance.SunIrr_Y_Irradiance");
    EXPECT_NEAR(irradiance,
                value(sim, "SunIrradiance.SunIrr_P_SolarConstant") *
                    std::pow(models::kAstronomicalUnit / 1.496e11, 2),
                0.2);  // the spacecraft is 7000 km off the Earth's centre
    for (int i = 1; i <= 8; ++i) {
        const std::string css = "CSSAsbShadow/CSS" + std::to_string(i) + ".";
        const Eigen::Vector3d boresight = vectorOf(sim, css + "CSS_P_Boresight_B").normalized();
        const double cosIncidence = boresight.dot(sunB);
        const double scale =
            value(sim, css + "CSS_P_MaxCurrent") / value(sim, css + "CSS_P_ReferenceIrradiance");
        const double direct =
            value(sim, css + "CSS_Y_Current") - value(sim, css + "CSS_Y_AlbedoCurrent");
        const bool plusY = boresight.y() > 0.0;
        EXPECT_EQ(cosIncidence > 0.0, plusY) << css;
        EXPECT_EQ(value(sim, css + "CSS_Y_Shadow"), 0.0) << css;
        if (plusY) {
            EXPECT_NEAR(direct, scale * cosIncidence * irradiance, 1e-12) << css;
        } else {
            EXPECT_EQ(direct, 0.0) << css;
        }
    }
    // Sun determination finds the moved Sun, and the drive commands the wings towards it.
    EXPECT_LT(std::acos(vectorOf(sim, "SunDet.SunDet_Y_SunVector_B").dot(sunB)), 1e-4);
    const double commanded = value(sim, "BaptaController.Bapta_Y_CommandedAngle");
    EXPECT_NEAR(commanded,
                std::fmod(std::atan2(-sunB.z(), sunB.x()) + 2 * models::kPi, 2 * models::kPi),
                1e-4);
    EXPECT_GT(std::abs(commanded - commandedBefore), 1.0);
    // The wings still face the true Sun, so the moved one is behind them: no current.
    EXPECT_GT(value(sim, "SAG1.SAG_Y_Incidence"), models::kPi / 2);
    EXPECT_EQ(value(sim, "SAG1.SAG_Y_Current"), 0.0);
    // The drive ran before the new command in this step; in the next it turns at its full rate
    // (the shortest way, +2.6 rad) instead of tracking the true Sun.
    const double wingBefore = value(sim, "SAG1.SAG_Y_Angle");
    ASSERT_TRUE(sim.step());
    const double rate = value(sim, "SAG1.SAG_P_MaxRate");
    EXPECT_NEAR(value(sim, "SAG1.SAG_Y_Angle"), wingBefore + 0.1 * rate, 1e-12);
    EXPECT_NEAR(value(sim, "SAG2.SAG_Y_Angle"), wingBefore + 0.1 * rate, 1e-12);
    EXPECT_GT(std::abs(value(sim, "SAG1.SAG_Y_Angle") - wingUnforced), 0.5 * 0.1 * rate);
}

// A forced "not in eclipse" in the umbra: the shadow is gone, whatever the geometry says, and
// the irradiance is the solar constant at the spacecraft's distance from the Sun.
TEST(ForcedDependencies, EclipseForcedOffInTheUmbraGivesFullSunlight) {
    Baseline& b = baseline();
    ASSERT_TRUE(b.sim);
    Simulator& sim = *b.sim;
    restore(sim, b.umbra);
    ASSERT_TRUE(sim.step());
    ASSERT_EQ(value(sim, "Eclipse.Eclipse_Y_Status"), 1.0);
    ASSERT_EQ(value(sim, "Eclipse.Eclipse_Y_ShadowFraction"), 1.0);
    ASSERT_EQ(value(sim, "SunIrradiance.SunIrr_Y_Irradiance"), 0.0);

    restore(sim, b.umbra);
    forceField(sim, "Eclipse.Eclipse_Y_Status", "false");
    ASSERT_TRUE(sim.step());
    const Field* status = sim.findField("Eclipse.Eclipse_Y_Status");
    bool actual = false;
    std::memcpy(&actual, status->actualElement(0), sizeof actual);
    EXPECT_TRUE(actual) << "the model keeps its own value (Fig 5.9)";
    EXPECT_EQ(value(sim, "Eclipse.Eclipse_Y_ShadowFraction"), 0.0);
    EXPECT_EQ(value(sim, "Eclipse.Eclipse_Y_Penumbra"), 0.0);
    EXPECT_EQ(value(sim, "SunIrradiance.SunIrr_U_Eclipse"), 0.0);

    const double distance =
        (vectorOf(sim, "Sun.Sun_Y_Position_J") - vectorOf(sim, "SCDynamics.SCDyn_Y_Position_J"))
            .norm();
    const double expected = value(sim, "SunIrradiance.SunIrr_P_SolarConstant") *
                            std::pow(models::kAstronomicalUnit / distance, 2);
    EXPECT_NEAR(value(sim, "SunIrradiance.SunIrr_Y_Irradiance") / expected, 1.0, 1e-9);
    EXPECT_GT(expected, 1300.0);
    // And the sensors see the Sun again.
    EXPECT_EQ(value(sim, "SunDet.SunDet_Y_Valid"), 1.0);
}

// One sensor's current forced inside the assembly: the aggregate, the link to the Sun
// determination and the determined Sun all see it; the sensor keeps its own current.
TEST(ForcedDependencies, ForcedSensorCurrentReachesTheAssemblyAndSunDetermination) {
    Baseline& b = baseline();
    ASSERT_TRUE(b.sim);
    Simulator& sim = *b.sim;
    const Special plain;
    const auto reference = stepFrom(sim, b.sunlit, plain);
    const Field* currents = sim.findField("CSSAsbShadow.CSS_Y_Currents");
    const Field* sun = sim.findField("SunDet.SunDet_Y_SunVector_B");
    const Eigen::Vector3d sunBefore = vectorOf(sim, "SunDet.SunDet_Y_SunVector_B");
    const double computed = value(sim, "CSSAsbShadow/CSS1.CSS_Y_Current");
    ASSERT_LE(value(sim, "CSSAsbShadow/CSS1.CSS_P_MaxCurrent"), 1.0);  // 0.9 mA is in range
    ASSERT_GT(std::abs(computed - 0.9), 0.1);
    ASSERT_EQ(value(sim, "SunDet.SunDet_Y_SensorsUsed"), 8.0);

    restore(sim, b.sunlit);
    forceField(sim, "CSSAsbShadow/CSS1.CSS_Y_Current", "0.9");
    ASSERT_TRUE(sim.step());
    EXPECT_EQ(value(sim, "CSSAsbShadow.CSS_Y_Currents", 0), 0.9);
    EXPECT_EQ(value(sim, "SunDet.SunDet_U_Currents", 0), 0.9);
    double actual = 0.0;
    std::memcpy(&actual, sim.findField("CSSAsbShadow/CSS1.CSS_Y_Current")->actualElement(0),
                sizeof actual);
    EXPECT_EQ(actual, computed) << "the sensor keeps its own current (Fig 5.9)";
    for (std::size_t i = 1; i < 8; ++i) {  // the other sensors are untouched
        EXPECT_EQ(currents->elementAsDouble(i), doubleAt(reference.at(currents), i)) << i;
    }
    // A brighter CSS1 pulls the least-squares Sun towards its boresight.
    const Eigen::Vector3d sunAfter = vectorOf(sim, "SunDet.SunDet_Y_SunVector_B");
    EXPECT_NE(effectiveBytes(*sun), reference.at(sun));
    const Eigen::Vector3d css1 = Eigen::Vector3d(1, 1, 1).normalized();
    EXPECT_GT(sunAfter.dot(css1), sunBefore.dot(css1) + 0.1);
}

}  // namespace leme
