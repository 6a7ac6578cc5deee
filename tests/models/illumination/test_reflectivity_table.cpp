// The reflectivity tables' orientation, proven by geography (NASA Earth Observatory albedo maps;
// TOMS reflectivity at 380 nm: Herman & Celarier, JGR 102, 1997: deserts dark in the UV, ice
// and snow near 90 %), and the loaders' error messages.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "models/illumination/reflectivity_table.h"

namespace leme {

namespace {

using namespace leme::models;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string albedoFile(const std::string& name) {
    return defaultResourceDirectory() + "/albedo/" + name;
}

double at(const ReflectivityTable& table, double latitudeDeg, double longitudeDeg) {
    return table.sample(latitudeDeg * kDeg, longitudeDeg * kDeg);
}

// Greenland's ice sheet and the Antarctic plateau bright, the ice-free Norwegian Sea (kept open
// by the Gulf Stream) and the equatorial Pacific dark. A table flipped north-south would put the
// Antarctic plateau's value at 80 N (Arctic sea ice, less bright), one flipped east-west would
// put Greenland at 40 E over the Barents Sea.
void expectPolarGeography(const ReflectivityTable& t, const std::string& name) {
    EXPECT_GT(at(t, 72, -40), 0.6) << name << ": Greenland";
    EXPECT_GT(at(t, -80, 90), 0.6) << name << ": Antarctica";
    EXPECT_LT(at(t, 0, -150), 0.2) << name << ": equatorial Pacific";
    EXPECT_LT(at(t, 72, 5), at(t, 72, -40) - 0.2) << name << ": Norwegian Sea vs Greenland";
    EXPECT_LT(at(t, 72, 40), at(t, 72, -40) - 0.2) << name << ": Barents Sea vs Greenland";
}

}  // namespace

TEST(ReflectivityTable, TomsOrientationByGeography) {
    const auto fine = loadTomsTable(albedoFile("earthReflectivityMean_1p25x1.dat"), kTomsFineOrder);
    EXPECT_EQ(fine.latitudeCount(), 180u);
    EXPECT_EQ(fine.longitudeCount(), 288u);
    const auto coarse =
        loadTomsTable(albedoFile("earthReflectivityMean_5x5.dat"), kTomsCoarseOrder);
    EXPECT_EQ(coarse.latitudeCount(), 36u);
    EXPECT_EQ(coarse.longitudeCount(), 72u);
    for (const auto* t : {&fine, &coarse}) {
        const std::string name = t == &fine ? "TOMS 1.25x1" : "TOMS 5x5";
        expectPolarGeography(*t, name);
        // Equatorial clouds over the Amazon and the Congo, clear skies over the Atlantic between.
        EXPECT_GT(at(*t, -1, -62), at(*t, -1, -25) + 0.08) << name << ": Amazon vs Atlantic";
        EXPECT_GT(at(*t, -1, 20), at(*t, -1, -25) + 0.08) << name << ": Congo vs Atlantic";
        // In the ultraviolet the Sahara is dark, unlike the visible.
        EXPECT_LT(at(*t, 23, 10), 0.2) << name << ": Sahara";
    }
}

TEST(ReflectivityTable, CeresOrientationByGeography) {
    const auto all = loadCeresTable(albedoFile("Earth_ALB_2018_CERES_All_1x1.csv"));
    const auto clear = loadCeresTable(albedoFile("Earth_ALB_2018_CERES_Clear_1x1.csv"));
    EXPECT_EQ(all.latitudeCount(), 180u);
    EXPECT_EQ(all.longitudeCount(), 360u);
    expectPolarGeography(all, "CERES all-sky");
    expectPolarGeography(clear, "CERES clear-sky");
    // Clear-sky: the Sahara and Arabia bright sand beside a dark Atlantic at the same latitude.
    EXPECT_GT(at(clear, 23, 10), 0.25);
    EXPECT_GT(at(clear, 22, 47), 0.25);
    EXPECT_LT(at(clear, 23, -40), 0.15);
    // Australia's desert brighter than the Pacific at its latitude.
    EXPECT_GT(at(clear, -25, 130), at(clear, -25, -130) + 0.05);
    // All-sky adds clouds: the Sahara stays brighter than the Atlantic trade-wind belt.
    EXPECT_GT(at(all, 23, 10), at(all, 23, -40) + 0.1);
}

TEST(ReflectivityTable, MeanPlusKSigmaAndBoxMean) {
    const auto mean = loadTomsTable(albedoFile("earthReflectivityMean_1p25x1.dat"), kTomsFineOrder);
    const auto sigma = loadTomsTable(albedoFile("earthReflectivityStd_1p25x1.dat"), kTomsFineOrder);
    const auto plus = combineMeanAndDeviation(mean, sigma, 1.0);
    EXPECT_NEAR(plus.at(100, 100), std::min(1.0, mean.at(100, 100) + sigma.at(100, 100)), 1e-15);
    // A box exactly one table cell gives that cell.
    const double lat0 = -90.0 + 100, lon0 = -180.0 + 1.25 * 100;
    EXPECT_DOUBLE_EQ(
        mean.boxMean(lat0 * kDeg, (lat0 + 1) * kDeg, lon0 * kDeg, (lon0 + 1.25) * kDeg),
        mean.at(100, 100));
}

TEST(ReflectivityTable, MalformedFilesNameTheFileAndLine) {
    const std::string path = ::testing::TempDir() + "bad_table.csv";
    {
        std::ofstream f(path);
        f << "0.1,0.2,0.3\n0.1,x,0.3\n";
    }
    try {
        loadCeresTable(path);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
    }
    {
        std::ofstream f(path);
        f << "0.1,0.2,0.3\n0.1,0.2\n";
    }
    try {
        loadCeresTable(path);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path + ":2: expected 3 values, found 2"),
                  std::string::npos)
            << e.what();
    }
    std::remove(path.c_str());
}

}  // namespace leme
