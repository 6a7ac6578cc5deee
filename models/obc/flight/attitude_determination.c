#include "attitude_determination.h"

#include <tgmath.h>

#include "flight_math.h"

void attdet_init(attdet_state* state) {
    const flight_quat none = {0, 0, 0, 0};
    state->q_init = none;
}

/* The orthonormal triad t1 = a, t2 = unit(a x b), t3 = t1 x t2. */
static int triad_frame(flight_vec3 a, flight_vec3 b, flight_real min_angle, flight_vec3 t[3]) {
    if (!flight_vec3_normalize(&a) || !flight_vec3_normalize(&b)) return 0;
    flight_vec3 c = flight_vec3_cross(a, b);
    if (!(flight_vec3_norm(c) > sin(min_angle)) || !flight_vec3_normalize(&c)) return 0;
    t[0] = a;
    t[1] = c;
    t[2] = flight_vec3_cross(a, c);
    return 1;
}

int attdet_triad(flight_vec3 s_b, flight_vec3 m_b, flight_vec3 s_j, flight_vec3 m_j,
                 flight_real min_angle, flight_quat* attitude_j) {
    flight_vec3 body[3];
    flight_vec3 ref[3];
    if (!triad_frame(s_b, m_b, min_angle, body) || !triad_frame(s_j, m_j, min_angle, ref)) {
        return 0;
    }
    /* m = sum_k ref_k body_k^T maps body vectors onto J2000 */
    flight_mat3 m;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            flight_real sum = 0;
            for (int k = 0; k < 3; ++k) {
                const flight_real rk[3] = {ref[k].x, ref[k].y, ref[k].z};
                const flight_real bk[3] = {body[k].x, body[k].y, body[k].z};
                sum += rk[r] * bk[c];
            }
            m.m[r][c] = sum;
        }
    }
    *attitude_j = flight_quat_from_matrix(&m);
    return 1;
}

flight_quat attdet_propagate(flight_quat attitude_j, flight_vec3 rate_b, flight_real dt) {
    const flight_quat turn = flight_quat_from_rotation_vector(flight_vec3_scale(rate_b, dt));
    return flight_quat_normalized(flight_quat_multiply(attitude_j, turn));
}

void attdet_step(const attdet_params* params, const attdet_inputs* inputs, attdet_state* state,
                 attdet_outputs* outputs) {
    int mode = inputs->mode_command;
    if (mode < ATTDET_MODE_NONE || mode > ATTDET_MODE_GYRO) mode = ATTDET_MODE_NONE;

    flight_quat measured = flight_quat_identity();
    int have_measurement = 0;
    if (mode == ATTDET_MODE_STR) {
        have_measurement = inputs->str_valid && flight_quat_is_valid(inputs->str_attitude_j);
        measured = flight_quat_normalized(inputs->str_attitude_j);
    } else if (mode == ATTDET_MODE_TRIAD) {
        have_measurement =
            inputs->sun_valid && inputs->mag_valid &&
            attdet_triad(inputs->sun_b, inputs->mag_field_b, inputs->sun_reference_j,
                         inputs->mag_reference_j, params->min_triad_angle, &measured);
    }

    int valid = 0;
    if (have_measurement) {
        state->q_init = measured;
        valid = 1;
    } else if (mode != ATTDET_MODE_NONE && inputs->rate_valid &&
               flight_vec3_is_finite(inputs->rate_b) && flight_quat_is_valid(state->q_init) &&
               inputs->dt >= 0) {
        state->q_init = attdet_propagate(state->q_init, inputs->rate_b, inputs->dt);
        valid = 1;
    }
    outputs->attitude_j = state->q_init;
    outputs->valid = valid;
    outputs->mode = mode;
}
