#include "fdir.h"

#include <tgmath.h>

#include "attitude_control.h"
#include "attitude_determination.h"
#include "flight_math.h"

void fdir_init(fdir_state* state) {
    fdir_counter* all[] = {&state->pointing, &state->sag1, &state->sag2, &state->beta,
                           &state->str,      &state->mgm,  &state->gyro, &state->css};
    for (unsigned i = 0; i < sizeof all / sizeof all[0]; ++i) fdir_counter_reset(all[i]);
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
    const flight_real sag1_error =
        fabs(flight_wrap_pi(inputs->sag_commanded_angle - inputs->sag1_angle));
    const flight_real sag2_error =
        fabs(flight_wrap_pi(inputs->sag_commanded_angle - inputs->sag2_angle));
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
