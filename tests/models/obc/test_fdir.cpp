// The FDIR's persistence counters (thesis 6.4.1: a fault after ten erring checks, cleared after
// ten good ones) and its fault tree (Fig 6.14).

#include <gtest/gtest.h>

#include "models/obc/flight/attitude_determination.h"
#include "models/obc/flight/fdir.h"

TEST(FdirCounter, RaisesAfterTenErrorsAndClearsAfterTenGoodChecks) {
    fdir_counter c;
    fdir_counter_reset(&c);
    for (int i = 1; i <= 9; ++i) {
        fdir_counter_check(&c, 1, 10);
        EXPECT_FALSE(c.fault) << i;
    }
    fdir_counter_check(&c, 1, 10);
    EXPECT_TRUE(c.fault);
    EXPECT_EQ(c.count, 10);
    fdir_counter_check(&c, 1, 10);  // saturates
    EXPECT_EQ(c.count, 10);
    for (int i = 1; i <= 9; ++i) {
        fdir_counter_check(&c, 0, 10);
        EXPECT_TRUE(c.fault) << i;
    }
    fdir_counter_check(&c, 0, 10);
    EXPECT_FALSE(c.fault);
    EXPECT_EQ(c.count, 0);
}

// An intermittent error makes the counter oscillate without raising the fault (Fig 6.19).
TEST(FdirCounter, IntermittentErrorsDoNotRaiseTheFault) {
    fdir_counter c;
    fdir_counter_reset(&c);
    for (int i = 0; i < 100; ++i) {
        fdir_counter_check(&c, i % 2 == 0, 10);
        EXPECT_FALSE(c.fault);
        EXPECT_LE(c.count, 1);
    }
}

// The mode selection agrees with the fault tree's top event
// STR and (MGM or (Eclipse or CSS)) and (Qinit or Gyro) (failed = true) in all 64 combinations.
TEST(FdirFaultTree, ModeIsNoneExactlyWhenTheTopEventHolds) {
    for (int bits = 0; bits < 64; ++bits) {
        const bool str = bits & 1, mgm = bits & 2, eclipse = bits & 4, css = bits & 8,
                   qinit = bits & 16, gyro = bits & 32;
        const int mode = fdir_select_attdet_mode(!str, !mgm, !(eclipse || css), !qinit, !gyro);
        const bool top = str && (mgm || (eclipse || css)) && (qinit || gyro);
        EXPECT_EQ(mode == ATTDET_MODE_NONE, top) << bits;
        int preferred = ATTDET_MODE_NONE;
        if (!str) {
            preferred = ATTDET_MODE_STR;
        } else if (!(mgm || eclipse || css)) {
            preferred = ATTDET_MODE_TRIAD;
        } else if (!(qinit || gyro)) {
            preferred = ATTDET_MODE_GYRO;
        }
        EXPECT_EQ(mode, preferred) << bits;
    }
}

// The equipment rules go through the persistence: a failed star tracker moves the commanded
// mode to TRIAD on the tenth check, not before.
TEST(Fdir, EquipmentFailureSwitchesTheModeAfterThePersistence) {
    const fdir_params params{10, 0.1, 0.1, 0.5};
    fdir_state state;
    fdir_init(&state);
    fdir_inputs in{};
    in.str_valid = 0;
    in.mgm_valid = 1;
    in.gyro_valid = 1;
    in.css_valid = 1;
    in.q_init = {0, 0, 0, 1};
    fdir_outputs out{};
    for (int i = 1; i <= 10; ++i) {
        fdir_step(&params, &in, &state, &out);
        EXPECT_EQ(out.attdet_mode, i < 10 ? ATTDET_MODE_STR : ATTDET_MODE_TRIAD) << i;
    }
    // beta coherence: in nominal mode a Sun 45 deg out of the XZ plane errs
    in.controller_mode = 2;
    in.sun_valid = 1;
    in.sun_b = {0.7071067811865476, 0.7071067811865476, 0};
    for (int i = 0; i < 10; ++i) fdir_step(&params, &in, &state, &out);
    EXPECT_TRUE(state.beta.fault);
    EXPECT_NEAR(out.beta_angle, 0.7853981633974483, 1e-12);
}
