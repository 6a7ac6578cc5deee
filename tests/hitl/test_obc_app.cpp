// The OBC application (leme-obc's and the firmware's cycle) in its float build. Reference: an
// analytic case. With the Sun along body +Y the four +Y sensors (normals (+-k, k, +-k), k =
// 1/sqrt 3) read k by the cosine law and least squares gives s = +Y exactly; Sun pointing then
// sees 90 deg from +X, and with no rate the PD torque is Kp * (pi/2) about +Z (100 N m/rad).
#include <gtest/gtest.h>

#include <cmath>

#include "models/obc/computer/obc_app.h"

namespace {

obc_frame sunAlongY(std::uint16_t sequence) {
    obc_frame f{};
    f.type = OBC_FRAME_SENSORS;
    f.sequence = sequence;
    f.time_ns = 42'000'000'000ULL;
    f.count = OBC_SENS_COUNT;
    f.values[OBC_SENS_MODE] = 1;  // Sun pointing
    f.values[OBC_SENS_RATE_VALID] = 1;
    const float k = 1.0f / std::sqrt(3.0f);
    for (unsigned i = 0; i < 8; ++i) f.values[OBC_SENS_CSS_0 + i] = (i & 2U) ? 0.0f : k;
    return f;
}

obc_frame decodeOne(const std::uint8_t* bytes, std::size_t size) {
    obc_parser p;
    obc_parser_init(&p);
    obc_parser_feed(&p, bytes, size);
    obc_frame f{};
    EXPECT_EQ(obc_parser_next(&p, &f), 1);
    return f;
}

}  // namespace

TEST(ObcApp, SunPointingCycleMatchesTheAnalyticTorque) {
    static obc_app app;
    obc_app_init(&app);
    std::uint8_t out[OBC_FRAME_MAX];
    EXPECT_EQ(obc_app_cycle(&app, out, sizeof out), 0U);  // no sensors yet: silence

    std::uint8_t in[OBC_FRAME_MAX];
    const obc_frame sensors = sunAlongY(77);
    obc_app_receive(&app, in, obc_frame_encode(&sensors, in, sizeof in));
    const std::size_t size = obc_app_cycle(&app, out, sizeof out);
    ASSERT_GT(size, 0U);
    const obc_frame c = decodeOne(out, size);
    EXPECT_EQ(c.type, OBC_FRAME_COMMANDS);
    EXPECT_EQ(c.time_ns, sensors.time_ns);  // the time of the sensors used
    EXPECT_EQ(c.values[OBC_CMD_ANSWERED_SEQ], 77.0f);
    EXPECT_EQ(c.values[OBC_CMD_CYCLE], 1.0f);
    EXPECT_EQ(c.values[OBC_CMD_SUN_VALID], 1.0f);
    const float pi = 3.14159265f;
    EXPECT_NEAR(c.values[OBC_CMD_POINTING_ERROR], pi / 2, 1e-5);
    EXPECT_NEAR(c.values[OBC_CMD_TORQUE_X], 0.0f, 1e-3);
    EXPECT_NEAR(c.values[OBC_CMD_TORQUE_X + 1], 0.0f, 1e-3);
    EXPECT_NEAR(c.values[OBC_CMD_TORQUE_X + 2], 100.0f * pi / 2, 1e-3);
    EXPECT_EQ(c.values[OBC_CMD_ARRAY_ANGLE], 0.0f);  // Sun along Y: every angle as good, hold

    // No new sensor frame since: the next cycle stays silent.
    EXPECT_EQ(obc_app_cycle(&app, out, sizeof out), 0U);
}

TEST(ObcApp, StandbyCommandsNoTorque) {
    static obc_app app;
    obc_app_init(&app);
    obc_frame sensors = sunAlongY(1);
    sensors.values[OBC_SENS_MODE] = 0;
    std::uint8_t in[OBC_FRAME_MAX];
    obc_app_receive(&app, in, obc_frame_encode(&sensors, in, sizeof in));
    std::uint8_t out[OBC_FRAME_MAX];
    const obc_frame c = decodeOne(out, obc_app_cycle(&app, out, sizeof out));
    for (int i = 0; i < 3; ++i) EXPECT_EQ(c.values[OBC_CMD_TORQUE_X + i], 0.0f);
}

// Nominal (nadir) mode from the navigation frame. Analytic case: at r = (R, 0, 0) with
// v = (0, v, 0) the nadir frame has body +X along J2000 +Y, +Y along -Z and +Z along -X, a turn of
// 120 deg about (-1, -1, 1)/sqrt 3 from the identity attitude; without a rate the torque is
// Kp * 2 pi / 3 about that axis. Without a fresh navigation frame the mode has no references.
TEST(ObcApp, NominalModeFliesToNadirFromTheNavigationFrame) {
    static obc_app app;
    obc_app_init(&app);
    obc_frame sensors = sunAlongY(5);
    sensors.values[OBC_SENS_MODE] = 2;  // nominal
    sensors.values[OBC_SENS_RATE_VALID] = 0;
    obc_frame nav{};
    nav.type = OBC_FRAME_NAVIGATION;
    nav.sequence = 4;
    nav.count = OBC_NAV_COUNT;
    nav.values[OBC_NAV_ATTITUDE_VALID] = 1;
    nav.values[OBC_NAV_ATTITUDE_X + 3] = 1;  // identity: w = 1
    nav.values[OBC_NAV_POSITION_VALID] = 1;
    nav.values[OBC_NAV_POSITION_X] = 7078137.0f;
    nav.values[OBC_NAV_VELOCITY_X + 1] = 7504.5f;

    std::uint8_t in[2 * OBC_FRAME_MAX];
    std::uint8_t out[OBC_FRAME_MAX];
    std::size_t n = obc_frame_encode(&sensors, in, sizeof in);
    obc_app_receive(&app, in, n);  // sensors alone: no nadir references
    obc_frame c = decodeOne(out, obc_app_cycle(&app, out, sizeof out));
    EXPECT_EQ(c.values[OBC_CMD_TORQUE_X + 2], 0.0f);

    n = obc_frame_encode(&nav, in, sizeof in);
    n += obc_frame_encode(&sensors, in + n, sizeof in - n);
    obc_app_receive(&app, in, n);
    c = decodeOne(out, obc_app_cycle(&app, out, sizeof out));
    const float pi = 3.14159265f;
    const float each = 100.0f * (2 * pi / 3) / std::sqrt(3.0f);
    EXPECT_NEAR(c.values[OBC_CMD_POINTING_ERROR], 2 * pi / 3, 1e-5);
    EXPECT_NEAR(c.values[OBC_CMD_TORQUE_X], -each, 1e-2);
    EXPECT_NEAR(c.values[OBC_CMD_TORQUE_X + 1], -each, 1e-2);
    EXPECT_NEAR(c.values[OBC_CMD_TORQUE_X + 2], each, 1e-2);

    nav.values[OBC_NAV_ATTITUDE_VALID] = 0;  // a failed star tracker: no torque
    n = obc_frame_encode(&nav, in, sizeof in);
    n += obc_frame_encode(&sensors, in + n, sizeof in - n);
    obc_app_receive(&app, in, n);
    c = decodeOne(out, obc_app_cycle(&app, out, sizeof out));
    EXPECT_EQ(c.values[OBC_CMD_TORQUE_X + 2], 0.0f);
}
