// Albedo per sensor: the irradiance on each CSS plane from the Earth cells in front of it
// (thesis 6.11, Bhanderi 2005), as opposed to n . A from the total albedo vector.

#include <gtest/gtest.h>

#include "kernel/calendar.h"
#include "models/illumination/albedo.h"
#include "tests/models/illumination/illumination_test_support.h"

namespace leme::models {

namespace {

struct SensorAlbedoBench : testing::IlluminationBench {
    SensorAlbedoBench() {
        add<Albedo>("Albedo");
        EXPECT_TRUE(set("Albedo.Albedo_P_Table", "Uniform"));
        EXPECT_TRUE(set("Albedo.Albedo_P_UniformReflectivity", "0.3"));
        // Sun and spacecraft over the same point (+X), 700 km up.
        EXPECT_TRUE(set("Albedo.Albedo_U_SunPosition_J", "[1.495978707e11,0,0]"));
        EXPECT_TRUE(set("Albedo.Albedo_U_SCPosition_J", "[7071008.8,0,0]"));
        // CSS1 nadir, CSS2 zenith, CSS3 +Y, CSS4 -Y, CSS5 45 deg down towards +Y, rest unused.
        EXPECT_TRUE(set("Albedo.Albedo_U_SensorNormals_B",
                        "[-1,0,0, 1,0,0, 0,1,0, 0,-1,0, -0.7071067811865476,0.7071067811865476,0,"
                        " 0,0,0, 0,0,0, 0,0,0]"));
        sim->timeKeeper().setEpoch(*parseUtc("2014-03-20T12:00:00Z"));
        start({"Albedo.AlbedoMain", "Albedo.AlbedoSC"});
        runFor(0);
    }
    double sensor(std::size_t i) const { return value("Albedo.Albedo_Y_SensorIrradiance", i); }
    double vector(std::size_t k) const { return value("Albedo.Albedo_Y_Vector_J", k); }
};

}  // namespace

// Seen from 700 km every visible cell lies within 64 deg of nadir, so a nadir-facing plate has
// all of them in front: its per-cell sum equals -x . A exactly (same cells, same weights).
TEST(SensorAlbedo, NadirSensorSeesEveryCellAndZenithNone) {
    SensorAlbedoBench b;
    EXPECT_GT(b.sensor(0), 50.0);
    EXPECT_NEAR(b.sensor(0), -b.vector(0), 1e-9 * b.sensor(0));
    EXPECT_EQ(b.sensor(1), 0.0);
    EXPECT_EQ(b.sensor(5), 0.0);  // a zero normal
}

// A sensor facing the horizon sees half the disc: more than n . A (which cancels by symmetry
// to about zero), the same on both sides, and less than nadir.
TEST(SensorAlbedo, HorizonSensorsSeeHalfTheDisc) {
    SensorAlbedoBench b;
    EXPECT_NEAR(b.vector(1), 0.0, 5e-3 * b.sensor(0));  // the grid is only nearly symmetric
    EXPECT_GT(b.sensor(2), 0.05 * b.sensor(0));
    EXPECT_LT(b.sensor(2), b.sensor(0));
    EXPECT_NEAR(b.sensor(2), b.sensor(3), 0.01 * b.sensor(2));
    // 45 deg between nadir and +Y: between the two.
    EXPECT_GT(b.sensor(4), b.sensor(2));
    EXPECT_LT(b.sensor(4), b.sensor(0));
}

// The sensors turn with the body: 180 deg about Z puts body +X (CSS2) on nadir.
TEST(SensorAlbedo, SensorsTurnWithTheAttitude) {
    SensorAlbedoBench b;
    const double nadir = b.sensor(0);
    ASSERT_TRUE(b.set("Albedo.Albedo_U_Attitude_J", "[0,0,1,0]"));
    b.runFor(100'000'000);
    EXPECT_NEAR(b.sensor(1), nadir, 1e-6 * nadir);
    EXPECT_EQ(b.sensor(0), 0.0);
}

}  // namespace leme::models
