#include "fdir.h"

#include <tgmath.h>

#include "attitude_control.h"
#include "attitude_determination.h"
#include "flight_math.h"

void fdir_init(fdir_state* state) {
    fdir_counter* all[] = {&state->pointing, &state->sag1, &state->sag2, &state->beta,
                           &state->str,      &state->mgm,  &state->gyro, &state->css};
    for (unsigned i = 0; i < sizeof all / sizeof all[0]; ++i) fdir_counter_reset(all[i]);
    state->sag1_expected = 0;
    state->sag2_expected = 0;
}

/* The expected angle one check on: towards the command by at most `reach`. */
static flight_real sag_follow(flight_real expected, flight_real commanded, flight_real measured,
                              flight_real reach, flight_real limit) {
    flight_real turn = flight_wrap_pi(commanded - expected);
    if (!(fabs(turn) <= FLIGHT_PI)) return expected; /* no number to follow: hold */
    if (fabs(turn) > FLIGHT_PI - limit) {
        /* Near the opposite angle the shortest way of the expected and the measured angle may
         * differ by a hair; a healthy wing is followed the way it goes. */
        const flight_real wing_turn = flight_wrap_pi(commanded - measured);
        if (wing_turn * turn < 0)
            turn += turn > 0 ? -FLIGHT_C(2) * FLIGHT_PI : FLIGHT_C(2) * FLIGHT_PI;
    }
    if (turn > reach) turn = reach;
    if (turn < -reach) turn = -reach;
    return flight_wrap_two_pi(expected + turn);
}

void fdir_sag_follow(const fdir_params* params, const fdir_inputs* inputs, fdir_state* state) {
    flight_real reach = params->sag_rate * inputs->elapsed;
    if (!(reach >= 0)) reach = 0; /* a negative or NaN rate or time moves nothing */
    state->sag1_expected = sag_follow(state->sag1_expected, inputs->sag_commanded_angle,
                                      inputs->sag1_angle, reach, params->sag_angle_limit);
    state->sag2_expected = sag_follow(state->sag2_expected, inputs->sag_commanded_angle,
                                      inputs->sag2_angle, reach, params->sag_angle_limit);
}

int fdir_select_attdet_mode(int str_ok, int mgm_ok, int sun_ok, int q_init_ok, int gyro_ok) {
    if (str_ok) return ATTDET_MODE_STR;
    if (mgm_ok && sun_ok) return ATTDET_MODE_TRIAD;
    if (q_init_ok && gyro_ok) return ATTDET_MODE_GYRO;
    return ATTDET_MODE_NONE;
}

void fdir_step(const fdir_params* params, const fdir_inputs* inputs, fdir_state* state,
               fdir_outputs* outputs) {
    const int n = params->persistence;

    if (inputs->controller_mode != CTRL_MODE_STANDBY && inputs->controller_active) {
        fdir_counter_check(&state->pointing,
                           !(inputs->pointing_error <= params->pointing_error_limit), n);
    }
    /* each wing against where a healthy drive would be (fdir_sag_follow) */
    const flight_real sag1_error = fabs(flight_wrap_pi(state->sag1_expected - inputs->sag1_angle));
    const flight_real sag2_error = fabs(flight_wrap_pi(state->sag2_expected - inputs->sag2_angle));
    fdir_counter_check(&state->sag1, !(sag1_error <= params->sag_angle_limit), n);
    fdir_counter_check(&state->sag2, !(sag2_error <= params->sag_angle_limit), n);

    flight_vec3 sun = inputs->sun_b;
    if (inputs->controller_mode == CTRL_MODE_NOMINAL && inputs->sun_valid &&
        flight_vec3_normalize(&sun)) {
        flight_real sin_beta = fabs(sun.y);
        if (sin_beta > 1) sin_beta = 1;
        outputs->beta_angle = asin(sin_beta);
        fdir_counter_check(&state->beta, outputs->beta_angle > params->beta_limit, n);
    }

    fdir_counter_check(&state->str, !inputs->str_valid, n);
    fdir_counter_check(&state->mgm, !inputs->mgm_valid, n);
    fdir_counter_check(&state->gyro, !inputs->gyro_valid, n);
    fdir_counter_check(&state->css, !inputs->css_valid, n);

    const int sun_ok = !inputs->eclipse && !state->css.fault;
    outputs->attdet_mode =
        fdir_select_attdet_mode(!state->str.fault, !state->mgm.fault, sun_ok,
                                flight_quat_is_valid(inputs->q_init), !state->gyro.fault);
    outputs->attdet_fault = outputs->attdet_mode == ATTDET_MODE_NONE;
}
