// Case study 7 (thesis 6.9, Table 6.7): the history tree of 18 nodes on the baseline with reaction
// wheels, built as a user would with `leme-cli run --session` and `leme-cli branch` from the
// journals of scenarios/case-studies/07-history-tree-wheels (branches.txt says which node branches
// from which, when). The checks assert each node's outcome in its physical form: the thesis's rpm
// and gain figures belong to an inertia and wheels it does not give (the folder's README says
// which parameters were chosen and why), so the references are conservation of angular momentum,
// the wheels' limits and the torque bound on a slew.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "tests/cli/cli_support.h"

namespace {

const std::string kFolder = LEME_SOURCE_DIR "/scenarios/case-studies/07-history-tree-wheels";

// The scenario's parameters the checks reason with (scenario.leme).
constexpr double kDt = 0.1;                                   // s, every model's step
constexpr double kWheelInertia = 0.05;                        // kg m^2, RW_P_WheelInertia
constexpr double kMaxTorque = 0.5;                            // N m per wheel, RW_P_MaxTorque
constexpr double kMaxSpeed = 6000.0 * std::numbers::pi / 30;  // rad/s, RW_P_MaxSpeed
constexpr double kInertia[3] = {310.0, 360.0, 530.0};         // kg m^2, SCDyn_P_Inertia (diagonal)
constexpr double kResidualRate = 0.025;                       // rad/s, the journals' residual rates
constexpr double kGyroNoise = 1e-5;                           // rad/s, Gyro_P_NoiseStdDev
constexpr double kManoeuvreStart = 4.0;                       // s, Ctrl_P_Mode = SunPointing
constexpr double kDeg = std::numbers::pi / 180.0;

const std::string kRecorded =
    "Monitor.Mon_Y_SunPointingError,Monitor.Mon_Y_SunDetError,Controller.Ctrl_Y_Torque_B,"
    "SCDynamics.SCDyn_Y_AngularMomentum_J,SCDynamics.SCDyn_Y_RotationalEnergy,"
    "SunDet.SunDet_Y_Valid,CSSAsbShadow.CSS_Y_Currents,Albedo.Albedo_Y_SensorIrradiance";

// One node's composed history, 0 to 300 s at 10 Hz: column name -> values.
struct History {
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;

    const std::vector<double>& operator()(const std::string& name) const {
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) throw std::runtime_error("no column " + name);
        return columns[static_cast<std::size_t>(it - names.begin())];
    }
    double at(const std::string& name, std::size_t i) const { return (*this)(name)[i]; }
    std::size_t size() const { return columns.front().size(); }
    std::size_t index(double t) const {  // the first frame at or after t
        const auto& time = (*this)("time");
        return static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), t - 1e-9) -
                                        time.begin());
    }
    double vectorNorm(const std::string& name, std::size_t i) const {
        return std::hypot(at(name + "[0]", i), at(name + "[1]", i), at(name + "[2]", i));
    }
    double wheelMomentum(std::size_t i) const {
        return kWheelInertia * vectorNorm("RW.RW_Y_Speed", i);
    }
    double pointingDeg(std::size_t i) const {
        return at("Monitor.Mon_Y_SunPointingError", i) / kDeg;
    }
    double finalPointingDeg() const { return pointingDeg(size() - 1); }
    // The first time from which the pointing error stays under 2 deg to the end, or -1.
    double convergedAt() const {
        std::size_t i = size();
        while (i > 0 && pointingDeg(i - 1) < 2.0) --i;
        return i == size() ? -1.0 : at("time", i);
    }
    double range(const std::string& name, double from) const {
        const auto& v = (*this)(name);
        const auto [lo, hi] =
            std::minmax_element(v.begin() + static_cast<long>(index(from)), v.end());
        return *hi - *lo;
    }
    double stddev(const std::string& name, double from) const {
        const auto& v = (*this)(name);
        double sum = 0.0, square = 0.0, n = 0.0;
        for (std::size_t i = index(from); i < v.size(); ++i, n += 1.0) {
            sum += v[i];
            square += v[i] * v[i];
        }
        return std::sqrt(std::max(0.0, square / n - (sum / n) * (sum / n)));
    }
};

History readCsv(const fs::path& path) {
    History h;
    std::istringstream in(readFile(path));
    std::string line;
    std::getline(in, line);
    for (std::stringstream header(line); std::getline(header, line, ',');) h.names.push_back(line);
    h.columns.resize(h.names.size());
    while (std::getline(in, line)) {
        std::stringstream row(line);
        for (auto& column : h.columns) {
            std::string cell;
            std::getline(row, cell, ',');
            column.push_back(std::stod(cell));
        }
    }
    return h;
}

struct Branch {
    std::string node, parent, at, journal;
};

std::vector<Branch> readBranches() {
    std::vector<Branch> out;
    for (const std::string& line : lines(readFile(kFolder + "/branches.txt"))) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream words(line);
        Branch b;
        words >> b.node >> b.parent >> b.at >> b.journal;
        out.push_back(b);
    }
    return out;
}

// Times at which a node's composed history had momentum put in from outside: a body rate, an
// attitude (it turns whatever momentum the body has) or a wheel speed set by hand. Between them
// no external torque acts, so SCDyn_Y_AngularMomentum_J must stay put.
std::vector<double> momentumInjections(const fs::path& session, const std::string& node,
                                       const std::map<std::string, Branch>& tree) {
    std::vector<double> times;
    std::string at = "1e9";
    for (std::string n = node; n != "-"; at = tree.at(n).at, n = tree.at(n).parent) {
        for (const std::string& line : lines(readFile(session / "nodes" / n / "journal.txt"))) {
            std::stringstream words(line);
            std::string time, command, path;
            words >> time >> command >> path;
            if (time.empty() || time[0] == '#' || std::stod(time) > std::stod(at)) continue;
            if (command == "set" && (path.starts_with("SCDynamics.SCDyn_Y_Rate_B") ||
                                     path.starts_with("SCDynamics.SCDyn_Y_Attitude_J") ||
                                     path.starts_with("RW.RW_Y_Speed")))
                times.push_back(std::stod(time));
        }
    }
    std::sort(times.begin(), times.end());
    return times;
}

class CaseStudy07 : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        session_ = scratch() / "case-07-tree";
        fs::remove_all(session_);
        for (const Branch& b : readBranches()) {
            tree_[b.node] = b;
            const std::string journal = kFolder + "/" + b.journal;
            const CliResult r =
                b.parent == "-"
                    ? cli("run " + kFolder + " --journal " + journal + " --until 300 --session " +
                          session_.string() + " --session-fields '" + kRecorded + "' --title 0")
                    : cli("branch " + session_.string() + " --from " + b.parent + " --at " + b.at +
                          " --journal " + journal + " --title " + b.node);
            ASSERT_EQ(r.exitCode, 0) << b.node << ": " << r.err;
        }
        for (const auto& [node, branch] : tree_) {
            const fs::path csv = session_ / ("export-" + node + ".csv");
            const CliResult r =
                cli("export " + session_.string() + " --node " + node + " --fields '" + kRecorded +
                    ",RW.RW_Y_Speed,SCDynamics.SCDyn_Y_Rate_B' --csv " + csv.string());
            ASSERT_EQ(r.exitCode, 0) << node << ": " << r.err;
            histories_[node] = readCsv(csv);
        }
    }
    static void TearDownTestSuite() { fs::remove_all(session_); }
    static const History& node(const std::string& name) { return histories_.at(name); }

    static fs::path session_;
    static std::map<std::string, Branch> tree_;
    static std::map<std::string, History> histories_;
};

fs::path CaseStudy07::session_;
std::map<std::string, Branch> CaseStudy07::tree_;
std::map<std::string, History> CaseStudy07::histories_;

}  // namespace

// One test: the tree is built once (about 15 s) and every check reads it.
TEST_F(CaseStudy07, TheHistoryTreeOfTable67) {
    ASSERT_EQ(histories_.size(), 18u);

    // --- The tree's shape: Table 6.7's 18 scenario numbers, each from its parent at its time.
    {
        const std::vector<std::string> expected = {"0\t-\t0-300",
                                                   "0.1\t0\t1-300",
                                                   "0.1.1\t0.1\t2-300",
                                                   "0.1.2\t0.1\t2-300",
                                                   "0.1.2.1\t0.1.2\t3-300",
                                                   "0.1.2.2\t0.1.2\t3-300",
                                                   "0.2\t0\t1-300",
                                                   "0.2.1\t0.2\t2-300",
                                                   "0.2.1.1\t0.2.1\t3-300",
                                                   "0.2.1.1.1\t0.2.1.1\t29.5-300",
                                                   "0.2.1.1.2\t0.2.1.1\t29.5-300",
                                                   "0.2.2\t0.2\t29.5-300",
                                                   "0.2.3\t0.2\t29.5-300",
                                                   "0.2.4\t0.2\t9.5-300",
                                                   "0.2.4.1\t0.2.4\t18.5-300",
                                                   "0.2.4.2\t0.2.4\t22-300",
                                                   "0.2.4.2.1\t0.2.4.2\t24.5-300",
                                                   "0.2.4.3\t0.2.4\t22-300"};
        const CliResult listed = cli("tree " + session_.string());
        ASSERT_EQ(listed.exitCode, 0) << listed.err;
        std::vector<std::string> rows;
        for (const std::string& line : lines(listed.out)) {
            if (line.empty() || line[0] == '#') continue;
            rows.push_back(line.substr(0, line.rfind('\t')));  // without the title
        }
        EXPECT_EQ(rows, expected);
    }

    for (const auto& [name, h] : histories_) {
        SCOPED_TRACE("node " + name);
        // --- The wheels never run past 6000 rpm (thesis 6.9).
        for (std::size_t i = 0; i < h.size(); ++i)
            for (int axis = 0; axis < 3; ++axis)
                ASSERT_LE(std::abs(h.at("RW.RW_Y_Speed[" + std::to_string(axis) + "]", i)),
                          kMaxSpeed * (1 + 1e-12))
                    << "t = " << h.at("time", i);

        // --- Angular momentum: wheels and body exchange it and nothing else acts, so the total
        // stays put after the node's last injection (Wie, Space Vehicle Dynamics and Control,
        // 7.2). The dynamics hold the wheels' momentum over each 0.1 s step, a first-order
        // coupling error bounded by dt * sum |w| |dh|; a lost or misdirected exchange would move
        // the total by the wheels' whole momentum (tens of N m s).
        const std::vector<double> injections = momentumInjections(session_, name, tree_);
        const std::size_t from = h.index((injections.empty() ? 0.0 : injections.back()) + kDt);
        auto total = [&](std::size_t i) {
            return std::array<double, 3>{h.at("SCDynamics.SCDyn_Y_AngularMomentum_J[0]", i),
                                         h.at("SCDynamics.SCDyn_Y_AngularMomentum_J[1]", i),
                                         h.at("SCDynamics.SCDyn_Y_AngularMomentum_J[2]", i)};
        };
        const auto h0 = total(from);
        double bound = 0.0;
        for (std::size_t i = from + 1; i < h.size(); ++i) {
            double dh = 0.0;
            for (int axis = 0; axis < 3; ++axis) {
                const std::string speed = "RW.RW_Y_Speed[" + std::to_string(axis) + "]";
                dh += std::pow(kWheelInertia * (h.at(speed, i) - h.at(speed, i - 1)), 2);
            }
            bound += kDt * h.vectorNorm("SCDynamics.SCDyn_Y_Rate_B", i) * std::sqrt(dh);
            const auto hi = total(i);
            ASSERT_LE(std::hypot(hi[0] - h0[0], hi[1] - h0[1], hi[2] - h0[2]), bound + 1e-9)
                << "t = " << h.at("time", i);
        }

        // --- Where the spacecraft ends at rest, its wheels hold all the momentum: |h| = |H|, to
        // the body's share left and the coupling error above.
        const std::size_t last = h.size() - 1;
        if (h.vectorNorm("SCDynamics.SCDyn_Y_Rate_B", last) < 1e-3) {
            const double H = std::hypot(h0[0], h0[1], h0[2]);
            const double bodyShare = kInertia[2] * h.vectorNorm("SCDynamics.SCDyn_Y_Rate_B", last);
            EXPECT_NEAR(h.wheelMomentum(last), H, bodyShare + bound + 1e-3);
        }
    }

    // --- 0.0, 0.1, 0.2: rest-to-rest turns from zero momentum. With |h| <= T t and I w = -h,
    // |w| <= (T / I_min) min(t, t_end - t), so a turn of theta takes at least
    // 2 sqrt(theta I_min / T), I_min = 310 kg m^2 and T = 0.5 sqrt(3) N m from the three wheels
    // together (the controller mixes Y and Z when the determined Sun leaves the XY plane).
    for (const std::string name : {"0", "0.1", "0.2"}) {
        SCOPED_TRACE("node " + name);
        const History& h = node(name);
        const double converged = h.convergedAt();
        ASSERT_GT(converged, 0.0) << "converges within 300 s";
        std::size_t rest = h.index(converged);
        while (rest < h.size() && h.vectorNorm("SCDynamics.SCDyn_Y_Rate_B", rest) > 5e-4) ++rest;
        ASSERT_LT(rest, h.size()) << "comes to rest";
        const double theta = h.at("Monitor.Mon_Y_SunPointingError", h.index(kManoeuvreStart));
        const double fastest = 2.0 * std::sqrt(theta * kInertia[0] / (kMaxTorque * std::sqrt(3.0)));
        EXPECT_GE(h.at("time", rest) - kManoeuvreStart, fastest);
    }
    // Thesis: the reference "converges in about 90 s"; body +X against the Sun takes longer.
    EXPECT_NEAR(node("0").convergedAt(), 90.0, 15.0);
    EXPECT_GT(node("0.2").convergedAt(), node("0").convergedAt());

    // --- 0.1.1, 0.1.2, 0.2.1: the residual rate's momentum I w0 ends in the wheels (the body at
    // rest). 0.2.1 turns +X from against the Sun onto it, so the X wheel ends with -I_x w0 / J:
    // -155 rad/s, -1480 rpm (Table 6.7: RWx = -1500 rpm).
    EXPECT_NEAR(node("0.1.1").wheelMomentum(node("0.1.1").size() - 1), kInertia[0] * kResidualRate,
                0.02 * kInertia[0] * kResidualRate);
    EXPECT_NEAR(node("0.1.2").wheelMomentum(node("0.1.2").size() - 1), kInertia[1] * kResidualRate,
                0.02 * kInertia[1] * kResidualRate);
    for (const std::string name : {"0.2.1", "0.2.1.1"}) {
        const History& h = node(name);
        EXPECT_GT(h.convergedAt(), 0.0) << name;
        EXPECT_NEAR(h.at("RW.RW_Y_Speed[0]", h.size() - 1),
                    -kInertia[0] * kResidualRate / kWheelInertia, 0.03 * 155.0)
            << name;
    }

    // --- 0.1.2.1, 0.1.2.2, 0.2.1.1: the gain (Kp, with Kd = 20 s x Kp) scales the loop. The
    // turn is limited by the wheels' torque, so all converge as 0.1.2 does, but the derivative
    // term passes the gyro's noise (1e-5 rad/s) to the torque: Kd x 1e-5 at the default gain and
    // more with the gain (Table 6.7: "converges but noise is observed").
    const std::string torque = "Controller.Ctrl_Y_Torque_B[2]";
    for (const std::string name : {"0.1.2", "0.1.2.1", "0.1.2.2"})
        EXPECT_GT(node(name).convergedAt(), 0.0) << name;
    EXPECT_NEAR(node("0.1.2").stddev(torque, 200) / (2000 * kGyroNoise), 1.0, 0.6);
    EXPECT_GT(node("0.1.2.2").stddev(torque, 200), 5 * node("0.1.2").stddev(torque, 200));
    EXPECT_GT(node("0.1.2.1").stddev(torque, 200), 1.5 * node("0.1.2.2").stddev(torque, 200));
    EXPECT_GT(node("0.2.1.1").stddev(torque, 200), 5 * node("0.2.1").stddev(torque, 200));

    // --- 0.2.1.1.1: the X wheel set to -5000 rpm with its drive stuck at full torque reaches its
    // limit and stays there; the controller keeps commanding the other wheels, but nothing can
    // take the body's momentum about X any more: the platform is driven away, never back to rest
    // or onto the Sun (Table 6.7: "accelerating the platform indefinitely").
    {
        const History& h = node("0.2.1.1.1");
        const std::size_t saturated = h.index(60.0);
        for (std::size_t i = saturated; i < h.size(); ++i)
            ASSERT_NEAR(h.at("RW.RW_Y_Speed[0]", i), -kMaxSpeed, 1e-9) << "t = " << h.at("time", i);
        EXPECT_LT(h.convergedAt(), 0.0);
        double slowest = 1e9, worst = 0.0;
        for (std::size_t i = saturated; i < h.size(); ++i) {
            slowest = std::min(slowest, h.vectorNorm("SCDynamics.SCDyn_Y_Rate_B", i));
            worst = std::max(worst, h.pointingDeg(i));
        }
        EXPECT_GT(slowest, 0.01) << "rad/s: the body never stops";
        EXPECT_GT(worst, 90.0) << "deg: swung away from the Sun after saturation";
        EXPECT_GT(h.finalPointingDeg(), 30.0);
        EXPECT_NEAR(node("0.2.1.1").finalPointingDeg(), 0.0, 2.0) << "its parent converges";
    }

    // --- 0.2.1.1.2: the X wheel frozen at 30 s keeps its speed. +X reaches the Sun, but the body
    // keeps spinning about X: without the X wheel, the momentum along the Sun line stays in the
    // body, |I_x w_x + J w_frozen| = |H| (Table 6.7: "almost stabilized ... convergence was not
    // possible").
    {
        const History& h = node("0.2.1.1.2");
        const double frozen = h.at("RW.RW_Y_Speed[0]", h.index(30.0));
        for (std::size_t i = h.index(30.0); i < h.size(); ++i)
            ASSERT_EQ(h.at("RW.RW_Y_Speed[0]", i), frozen);
        const std::size_t last = h.size() - 1;
        EXPECT_LT(h.finalPointingDeg(), 2.0);
        const double spin = h.at("SCDynamics.SCDyn_Y_Rate_B[0]", last);
        EXPECT_GT(std::abs(spin), 0.01) << "rad/s";
        const double H = h.vectorNorm("SCDynamics.SCDyn_Y_AngularMomentum_J", last);
        EXPECT_NEAR(std::abs(kInertia[0] * spin + kWheelInertia * frozen), H, 0.02 * H);
    }

    // --- 0.2.2: the Y wheel set to its limit at 30 s, mid-turn, holds there while the turn needs
    // it; the other wheels take over and the spacecraft still reaches the Sun (Table 6.7: "the
    // S/C remains nearly stable").
    {
        const History& h = node("0.2.2");
        for (std::size_t i = h.index(30.0); i < h.index(45.0); ++i)
            ASSERT_NEAR(h.at("RW.RW_Y_Speed[1]", i), -kMaxSpeed, 1e-9) << "t = " << h.at("time", i);
        EXPECT_GT(h.convergedAt(), 0.0);
    }

    // --- 0.2.3: eclipse forced from 30 to 60 s: no Sun vector, no torque, so the wheels keep
    // their speeds and the body coasts with its rotational energy (torque-free, w.(w x H) = 0);
    // back in the light the spacecraft is oriented to the Sun, later than 0.2.
    {
        const History& h = node("0.2.3");
        const std::size_t dark = h.index(30.5), light = h.index(59.9);
        const double energy = h.at("SCDynamics.SCDyn_Y_RotationalEnergy", dark);
        for (std::size_t i = dark; i <= light; ++i) {
            ASSERT_EQ(h.at("SunDet.SunDet_Y_Valid", i), 0.0) << "t = " << h.at("time", i);
            for (int axis = 0; axis < 3; ++axis) {
                const std::string speed = "RW.RW_Y_Speed[" + std::to_string(axis) + "]";
                ASSERT_EQ(h.at(speed, i), h.at(speed, dark));
            }
            ASSERT_NEAR(h.at("SCDynamics.SCDyn_Y_RotationalEnergy", i), energy, 1e-6 * energy);
        }
        EXPECT_GT(h.convergedAt(), node("0.2").convergedAt());
    }

    // --- 0.2.4: over a strongly reflecting area with the reflectivity at mean + 2 sigma, the
    // albedo biases the CSS Sun determination and the controller points +X at the determined
    // Sun: the pointing error ends as large as the determination error (Table 6.7: 27 deg).
    {
        const History& h = node("0.2.4");
        const double determination = h.at("Monitor.Mon_Y_SunDetError", h.size() - 1) / kDeg;
        EXPECT_GT(h.finalPointingDeg(), 10.0);
        EXPECT_NEAR(h.finalPointingDeg(), determination, 2.0);
    }

    // --- 0.2.4.1: noise and bias on CSS5 through the adapter @Css5Error (bias 0.2 mA, noise 0.1
    // mA, one draw a second): the session's journal holds the 281 values that reached the line's
    // bias; their mean and spread are the adapter's, and the attitude jitters.
    {
        std::vector<double> bias;
        for (const std::string& line :
             lines(readFile(session_ / "nodes" / "0.2.4.1" / "journal.txt"))) {
            std::stringstream words(line);
            std::string time, command, path;
            double value = 0.0;
            if (words >> time >> command >> path >> value && path == "Css5Line.Gain_P_Bias")
                bias.push_back(value);
        }
        ASSERT_EQ(bias.size(), 281u);
        double mean = 0.0, square = 0.0;
        for (double b : bias) mean += b / static_cast<double>(bias.size());
        for (double b : bias) square += (b - mean) * (b - mean) / static_cast<double>(bias.size());
        EXPECT_NEAR(mean, 0.2, 4 * 0.1 / std::sqrt(281.0));  // 4 sigma of the sample mean
        EXPECT_NEAR(std::sqrt(square), 0.1, 0.02);
        EXPECT_GT(node("0.2.4.1").stddev("SCDynamics.SCDyn_Y_Rate_B[2]", 200),
                  5 * node("0.2.4").stddev("SCDynamics.SCDyn_Y_Rate_B[2]", 200));
    }

    // --- 0.2.4.2, 0.2.4.2.1: CSS1 and CSS6 swapped through link/unlink at 22.5 s: the Sun
    // determination is wrong where CSS1 is lit and CSS6 not, the attitude never settles, and
    // removing the albedo at 25 s does not help (it oscillates).
    {
        const History& swapped = node("0.2.4.2");
        const History& clean = node("0.2.4.2.1");
        EXPECT_GT(swapped.finalPointingDeg(), node("0.2.4").finalPointingDeg() + 10.0);
        EXPECT_LT(clean.convergedAt(), 0.0);
        for (std::size_t i = clean.index(25.1); i < clean.size(); ++i)
            for (int css = 0; css < 8; ++css)
                ASSERT_EQ(
                    clean.at("Albedo.Albedo_Y_SensorIrradiance[" + std::to_string(css) + "]", i),
                    0.0);
        EXPECT_GT(clean.range("Monitor.Mon_Y_SunPointingError", 200) / kDeg, 10.0);
    }

    // --- 0.2.4.3: CSS7 and CSS8 swapped: the loop settles where the two read alike, and a swap
    // of two equal signals changes nothing: 0.2.4's final attitude.
    {
        const History& h = node("0.2.4.3");
        const std::size_t last = h.size() - 1;
        EXPECT_NEAR(h.at("CSSAsbShadow.CSS_Y_Currents[6]", last),
                    h.at("CSSAsbShadow.CSS_Y_Currents[7]", last), 0.02);
        EXPECT_NEAR(h.finalPointingDeg(), node("0.2.4").finalPointingDeg(), 1.0);
    }
}
