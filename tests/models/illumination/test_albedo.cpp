// Albedo (Bhanderi 2005) against an independent reference: a uniformly reflecting Lambertian
// sphere with the Sun at the zenith of the sub-satellite point. By symmetry the reflected
// irradiance on a nadir-facing plate at altitude h is a one-dimensional integral over the
// Earth-central angle g from the sub-satellite point (cell at R, spacecraft at r = R + h):
//   E = (rho E_sun / pi) * Int_0^acos(R/r) cos(g) cos(theta_sat) cos(theta_nadir) / d^2
//                                          * 2 pi R^2 sin(g) dg
//   d^2 = R^2 + r^2 - 2 R r cos(g), cos(theta_sat) = (r cos(g) - R)/d, cos(theta_nadir) =
//   (r - R cos(g))/d.
// It is integrated here with Simpson's rule on 20 000 intervals, with no part of the model's
// grid code (Bhanderi, "Spacecraft Attitude Determination with Earth Albedo Corrected Sun
// Sensor Measurements", PhD thesis, Aalborg 2005, ch. 3, eq. 3.10 for the cell term).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>

#include "kernel/calendar.h"
#include "models/illumination/albedo.h"
#include "models/illumination/albedo_grid.h"
#include "tests/models/illumination/illumination_test_support.h"

namespace leme {

namespace {

using models::Albedo;
using models::AlbedoGrid;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// The nadir-plate integral above (with_nadir_cosine) or the plain sum of irradiances.
double sphereReference(double rho, double sunIrradiance, double altitude, bool withNadirCosine) {
    const double R = AlbedoGrid::kEarthRadius;
    const double r = R + altitude;
    const double gMax = std::acos(R / r);
    const int n = 20000;
    auto integrand = [&](double g) {
        const double d2 = R * R + r * r - 2 * R * r * std::cos(g);
        const double d = std::sqrt(d2);
        const double cosSat = std::max(0.0, (r * std::cos(g) - R) / d);
        const double cosNadir = withNadirCosine ? (r - R * std::cos(g)) / d : 1.0;
        return std::cos(g) * cosSat * cosNadir / d2 * 2 * kPi * R * R * std::sin(g);
    };
    const double step = gMax / n;
    double sum = integrand(0.0) + integrand(gMax);
    for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * integrand(i * step);
    return rho * sunIrradiance / kPi * sum * step / 3.0;
}

struct AlbedoBench : testing::IlluminationBench {
    Albedo* albedo = nullptr;
    AlbedoBench() {
        albedo = &add<Albedo>("Albedo");
        EXPECT_TRUE(set("Albedo.Albedo_P_Table", "Uniform"));
        EXPECT_TRUE(set("Albedo.Albedo_P_UniformReflectivity", "0.3"));
        sim->timeKeeper().setEpoch(*parseUtc("2014-03-20T12:00:00Z"));
        start({"Albedo.AlbedoMain", "Albedo.AlbedoSC"});
    }
    // Sun and spacecraft both along `direction` (J2000), the spacecraft at `altitude`.
    void place(const Eigen::Vector3d& direction, double altitude) {
        const Eigen::Vector3d u = direction.normalized();
        const Eigen::Vector3d sun = 1.495978707e11 * u;
        const Eigen::Vector3d sc = (AlbedoGrid::kEarthRadius + altitude) * u;
        auto text = [](const Eigen::Vector3d& v) {
            return "[" + std::to_string(v.x()) + "," + std::to_string(v.y()) + "," +
                   std::to_string(v.z()) + "]";
        };
        EXPECT_TRUE(set("Albedo.Albedo_U_SunPosition_J", text(sun)));
        EXPECT_TRUE(set("Albedo.Albedo_U_SCPosition_J", text(sc)));
    }
    // Irradiance on a nadir plate: nadir . albedo vector.
    double nadirPlate(const Eigen::Vector3d& direction) const {
        const Eigen::Vector3d v(value("Albedo.Albedo_Y_Vector_J", 0),
                                value("Albedo.Albedo_Y_Vector_J", 1),
                                value("Albedo.Albedo_Y_Vector_J", 2));
        return -direction.normalized().dot(v);
    }
};

}  // namespace

// The default grid is the thesis's 1 deg x 5 deg: 180 x 72 = 12 960 cells, half of them lit.
TEST(Albedo, DefaultGridHasTheThesisCellCount) {
    AlbedoBench bench;
    bench.place({1, 0, 0}, 700e3);
    bench.runFor(0);
    EXPECT_EQ(bench.value("Albedo.Albedo_Y_CellCount"), 12960.0);
    EXPECT_NEAR(bench.value("Albedo.Albedo_Y_LitCells"), 6480.0, 200.0);
}

// Uniform rho = 0.3 at 700 km and 2000 km over the sub-solar point: the nadir plate and the
// total both within 1 % of the sphere integral.
TEST(Albedo, NadirPlateOverTheSubSolarPointMatchesTheSphereIntegral) {
    for (double altitude : {700e3, 2000e3}) {
        AlbedoBench bench;
        const Eigen::Vector3d direction(0.3, -0.8, 0.2);
        bench.place(direction, altitude);
        bench.runFor(0);
        const double plate = sphereReference(0.3, 1361.0, altitude, true);
        const double total = sphereReference(0.3, 1361.0, altitude, false);
        EXPECT_NEAR(bench.nadirPlate(direction), plate, 0.01 * plate) << altitude;
        EXPECT_NEAR(bench.value("Albedo.Albedo_Y_Irradiance"), total, 0.01 * total) << altitude;
    }
}

// Steered live: the grid is rebuilt at the next step, and 0.5 x 1, 1 x 5 and 2 x 2 deg agree
// within 2 %.
TEST(Albedo, ResultDoesNotDependOnTheGridResolution) {
    AlbedoBench bench;
    const Eigen::Vector3d direction(-0.5, 0.4, -0.6);
    bench.place(direction, 700e3);
    bench.runFor(0);
    const double coarse = bench.nadirPlate(direction);
    struct Resolution {
        double lat, lon, cells;
    };
    for (const Resolution& res :
         {Resolution{0.5, 1.0, 360.0 * 360}, Resolution{2.0, 2.0, 90.0 * 180}}) {
        ASSERT_TRUE(bench.set("Albedo.Albedo_P_LatResolution", std::to_string(res.lat * kDeg)));
        ASSERT_TRUE(bench.set("Albedo.Albedo_P_LonResolution", std::to_string(res.lon * kDeg)));
        bench.runFor(100'000'000);
        EXPECT_EQ(bench.value("Albedo.Albedo_Y_CellCount"), res.cells);
        EXPECT_NEAR(bench.nadirPlate(direction), coarse, 0.02 * coarse)
            << res.lat << " " << res.lon;
    }
}

// The Sun behind the Earth lights none of the cells the spacecraft sees.
TEST(Albedo, NightSideGivesNoAlbedo) {
    AlbedoBench bench;
    bench.place({0, 1, 0}, 700e3);
    ASSERT_TRUE(bench.set("Albedo.Albedo_U_SunPosition_J", "[0,-1.5e11,0]"));
    bench.runFor(0);
    EXPECT_EQ(bench.value("Albedo.Albedo_Y_Irradiance"), 0.0);
    EXPECT_EQ(bench.value("Albedo.Albedo_Y_SeenCells"), 0.0);
}

// The real tables load and turn with the Earth: TOMS mean, mean + 1 sigma (brighter), CERES.
TEST(Albedo, TablesAreSelectableLive) {
    AlbedoBench bench;
    const Eigen::Vector3d direction(1, 0.2, 0.1);
    bench.place(direction, 700e3);
    ASSERT_TRUE(bench.set("Albedo.Albedo_P_Table", "TomsMean"));
    bench.runFor(0);
    const double mean = bench.value("Albedo.Albedo_Y_Irradiance");
    ASSERT_TRUE(bench.set("Albedo.Albedo_P_SigmaFactor", "1"));
    bench.runFor(100'000'000);
    const double plusSigma = bench.value("Albedo.Albedo_Y_Irradiance");
    ASSERT_TRUE(bench.set("Albedo.Albedo_P_Table", "CeresAllSky"));
    bench.runFor(100'000'000);
    const double ceres = bench.value("Albedo.Albedo_Y_Irradiance");
    EXPECT_GT(mean, 0.0);
    EXPECT_GT(plusSigma, mean);
    EXPECT_GT(ceres, 0.0);
}

// Speed of the 12 960-cell grid (informative in Debug; the budget is 0.1 ms per cycle in
// Release for the whole baseline).
TEST(Albedo, CycleTime) {
    AlbedoBench bench;
    bench.place({1, 0.3, 0.2}, 700e3);
    bench.runFor(0);
    const auto start = std::chrono::steady_clock::now();
    bench.runFor(100'000'000'0);  // 10 s at 10 Hz: 100 cycles
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RecordProperty("AlbedoCycleMicroseconds", std::to_string(seconds / 100 * 1e6));
    std::printf("Albedo cycle (AlbedoMain + AlbedoSC, 12960 cells): %.1f us\n",
                seconds / 100 * 1e6);
}

}  // namespace leme
