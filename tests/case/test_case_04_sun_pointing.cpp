// Case study 4 (thesis 6.6, Table 6.6): the nadir-to-Sun manoeuvres a-h, each replayed from its
// journal in scenarios/case-studies/04-sun-pointing. The thesis reports curves (Figs 6.26-6.37),
// so the checks are the geometry at the start and the orderings its text states, not numbers
// read off a plot (scenarios/case-studies/04-sun-pointing/README.md says which and why).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "kernel/journal.h"
#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

namespace {

const std::string kFolder = "scenarios/case-studies/04-sun-pointing";
constexpr double kCommand = 300.0;  // s: every journal commands Sun pointing here
constexpr double kEnd = 420.0;      // s: two minutes of manoeuvre
constexpr double kSettled = 2.0;    // deg: pointing within this to the end counts as settled

Eigen::Vector3d vector3(const Simulator& sim, const std::string& path) {
    return {value(sim, path, 0), value(sim, path, 1), value(sim, path, 2)};
}

// What a manoeuvre did, from the Sun-pointing command to the end.
struct Manoeuvre {
    Eigen::Vector3d sunAtStart_B{0, 0, 0};  // true Sun, body frame
    double detErrorAtStart = 0;             // deg, Sun determination error
    int sensorsAtStart = 0;
    Eigen::Vector3d firstTorque_B{0, 0, 0};  // the first torque the manoeuvre commanded
    double overshoot = 0;                    // deg: how far the Sun went past body +X
    double settling = -1;                    // s after the command; negative: never
    double finalError = 0;                   // deg
    double largestLaterTorqueY = 0;          // N m, after the first torque
    bool wingShadowsCss1And2 = false;        // at the command
};

// The Sun's azimuth in the body XY plane, unwrapped: it starts on the +Y side (positive) and
// the manoeuvre brings it to 0; past 0 (negative) is overshoot.
class Azimuth {
  public:
    double next(const Eigen::Vector3d& sun) {
        const double raw = degrees(std::atan2(sun.y(), sun.x()));
        if (started_) {
            double step = raw - last_;
            while (step > 180) step -= 360;
            while (step < -180) step += 360;
            unwrapped_ += step;
        } else {
            unwrapped_ = raw;
            started_ = true;
        }
        last_ = raw;
        return unwrapped_;
    }

  private:
    bool started_ = false;
    double last_ = 0;
    double unwrapped_ = 0;
};

Manoeuvre fly(char letter) {
    Manoeuvre m;
    auto sim = loadScenarioFolder(kFolder);
    if (!sim) {
        ADD_FAILURE() << "no scenario";
        return m;
    }
    const std::string file =
        std::string(LEME_SOURCE_DIR) + "/" + kFolder + "/" + letter + ".journal";
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::vector<JournalEntry> entries;
    std::string problem;
    if (!parseJournal(text.str(), file, entries, problem)) {
        ADD_FAILURE() << problem;
        return m;
    }
    sim->scheduleJournal(std::move(entries), file);

    if (!sim->run(seconds(kCommand))) ADD_FAILURE() << letter << ": run to the command";
    m.sunAtStart_B = vector3(*sim, "Sun_J2BF.FrameRot_Y_Vector_B").normalized();
    m.wingShadowsCss1And2 = value(*sim, "CSSAsbShadow/CSS1.CSS_Y_Shadow") != 0 &&
                            value(*sim, "CSSAsbShadow/CSS2.CSS_Y_Shadow") != 0;

    Azimuth azimuth;
    bool first = true;
    double lowest = 1e9;
    const auto id = sim->addInstantObserver([&](Nanoseconds t) {
        const double time = static_cast<double>(t) * 1e-9;
        if (time < kCommand - 1e-6) return;
        const Eigen::Vector3d torque = vector3(*sim, "Controller.Ctrl_Y_Torque_B");
        if (first) {
            m.detErrorAtStart = degrees(value(*sim, "Monitor.Mon_Y_SunDetError"));
            m.sensorsAtStart = static_cast<int>(value(*sim, "SunDet.SunDet_Y_SensorsUsed"));
        }
        if (m.firstTorque_B.norm() == 0 && torque.norm() > 0)
            m.firstTorque_B = torque;
        else
            m.largestLaterTorqueY = std::max(m.largestLaterTorqueY, torque.y());
        first = false;
        lowest = std::min(lowest, azimuth.next(vector3(*sim, "Sun_J2BF.FrameRot_Y_Vector_B")));
        const double error = degrees(value(*sim, "Monitor.Mon_Y_SunPointingError"));
        if (error >= kSettled)
            m.settling = -1;
        else if (m.settling < 0)
            m.settling = time - kCommand;
        m.finalError = error;
    });
    if (!sim->run(seconds(kEnd))) ADD_FAILURE() << letter << ": run to the end";
    sim->removeInstantObserver(id);
    m.overshoot = std::max(0.0, -lowest);
    return m;
}

// The eight manoeuvres, flown once for all the checks.
const std::map<char, Manoeuvre>& manoeuvres() {
    static const std::map<char, Manoeuvre> all = [] {
        std::map<char, Manoeuvre> r;
        for (char c = 'a'; c <= 'h'; ++c) {
            r[c] = fly(c);
            const Manoeuvre& m = r[c];
            std::printf(
                "%c: det error %.2f deg with %d sensors, first torque [%.1f %.1f %.1f], "
                "overshoot %.2f deg, settled in %.1f s, final %.3f deg\n",
                c, m.detErrorAtStart, m.sensorsAtStart, m.firstTorque_B.x(), m.firstTorque_B.y(),
                m.firstTorque_B.z(), m.overshoot, m.settling, m.finalError);
        }
        return r;
    }();
    return all;
}

const Manoeuvre& at(char letter) { return manoeuvres().at(letter); }

}  // namespace

// Fig 6.24 / 6.25-l: at the command the spacecraft points to nadir with the Sun perpendicular to
// +Z, on the -X+Y side: the manoeuvre is a turn about Z of more than 90 deg.
TEST(Case04SunPointing, EveryManoeuvreStartsFromTheFig624Geometry) {
    for (const auto& [letter, m] : manoeuvres()) {
        SCOPED_TRACE(std::string(1, letter));
        EXPECT_LT(std::abs(m.sunAtStart_B.z()), 0.05);
        EXPECT_LT(m.sunAtStart_B.x(), 0.0);
        EXPECT_GT(m.sunAtStart_B.y(), 0.0);
        EXPECT_TRUE(m.wingShadowsCss1And2 == (letter != 'b' && letter != 'f'));
    }
}

// 6.6.1: in a, the +Y wing's shadow leaves two sensors and a large determination error (two
// sensors give the mean of their boresights, 14 deg from this Sun; the thesis's "higher than
// 20 deg" is its own geometry's); 6.6.2: in b, with the wings at 90 deg, four sensors are lit and
// the error is near zero (the cosine law is exact with three or more).
TEST(Case04SunPointing, AStartsWithAHighDeterminationErrorAndBWithALowOne) {
    EXPECT_GT(at('a').detErrorAtStart, 10.0);
    EXPECT_EQ(at('a').sensorsAtStart, 2);
    EXPECT_LT(at('b').detErrorAtStart, 0.1);
    EXPECT_EQ(at('b').sensorsAtStart, 4);
}

// 6.6.3: the failure leaves one lit sensor, the determined Sun is its boresight (35 deg out of
// the XY plane) and the first torque sends +X the wrong way: a's turns about +Z only, c's as
// much about -Y, pitching +X away from the Sun. As more sensors light up the torque "changes
// axes": its Y component turns positive.
TEST(Case04SunPointing, CFirstTorqueGoesTheWrongWayThenChangesAxes) {
    const Manoeuvre& a = at('a');
    const Manoeuvre& c = at('c');
    EXPECT_EQ(c.sensorsAtStart, 1);
    EXPECT_GT(c.detErrorAtStart, a.detErrorAtStart);
    ASSERT_GT(a.firstTorque_B.z(), 0.0);
    EXPECT_LT(std::abs(a.firstTorque_B.y()), 0.01 * a.firstTorque_B.z());
    EXPECT_LT(c.firstTorque_B.y(), -0.5 * c.firstTorque_B.z());
    EXPECT_GT(c.largestLaterTorqueY, 0.0);
}

// Every manoeuvre ends on the Sun (6.6: "eventually the pointing error converges").
TEST(Case04SunPointing, EveryManoeuvreSettles) {
    for (const auto& [letter, m] : manoeuvres()) {
        SCOPED_TRACE(std::string(1, letter));
        EXPECT_GE(m.settling, 0.0);
        EXPECT_LT(m.finalError, 0.5);
    }
}

// 6.6.4: the 5 N m limit makes convergence slower and the overshoot higher: each limited
// manoeuvre against its unlimited twin (d-c, e-a, f-b, h-g); the ideal torques manoeuvre "in a
// few seconds".
TEST(Case04SunPointing, TheTorqueLimitSlowsAndOvershoots) {
    for (const auto& [limited, unlimited] :
         std::vector<std::pair<char, char>>{{'d', 'c'}, {'e', 'a'}, {'f', 'b'}, {'h', 'g'}}) {
        SCOPED_TRACE(std::string(1, limited) + " against " + unlimited);
        EXPECT_GT(at(limited).settling, 2 * at(unlimited).settling);
        EXPECT_GT(at(limited).overshoot, 10 * at(unlimited).overshoot);
        EXPECT_LT(at(unlimited).settling, 20.0);
    }
}

// 6.6.5: "a similar behaviour of overshooting" for e, the limit without the failure, as for d.
// (The thesis's e also settles sooner; here it settles within 15 % of d: the failure's wrong
// first second spins d up less about Z, which costs it less overshoot. README.)
TEST(Case04SunPointing, DAndEOvershootAlike) {
    EXPECT_NEAR(at('d').overshoot, at('e').overshoot, 0.25 * at('e').overshoot);
    EXPECT_NEAR(at('d').settling, at('e').settling, 0.15 * at('e').settling);
}

// 6.6.6: f (wings at 90 deg, four sensors) overshoots "basically the same" as e: the overshoot
// comes from the torque limit against the gains, not from the determination.
TEST(Case04SunPointing, FOvershootsAboutAsMuchAsE) {
    EXPECT_NEAR(at('f').overshoot, at('e').overshoot, 0.1 * at('e').overshoot);
}

// 6.6.7-6.6.8: the 20 deg elevation mask delays the use of four sensors and with them the
// braking: more overshoot than without the mask, unlimited (g against a) and, "clearly
// greater", limited (h against e).
TEST(Case04SunPointing, TheElevationMaskIncreasesTheOvershoot) {
    EXPECT_GT(at('g').overshoot, at('a').overshoot);
    EXPECT_GT(at('h').overshoot, 1.3 * at('e').overshoot);
    EXPECT_GT(at('h').settling, at('e').settling);
}

}  // namespace leme
