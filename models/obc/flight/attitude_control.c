#include "attitude_control.h"

#include "flight_math.h"

int attitude_control_nadir_target(flight_vec3 position_j, flight_vec3 velocity_j,
                                  flight_quat* target_j) {
    flight_vec3 z = flight_vec3_scale(position_j, FLIGHT_C(-1));
    flight_vec3 y = flight_vec3_cross(velocity_j, position_j); /* -(r x v): minus orbit normal */
    if (!flight_vec3_normalize(&z) || !flight_vec3_normalize(&y)) return 0;
    const flight_vec3 x = flight_vec3_cross(y, z);
    /* columns: the body axes in J2000, so v_J = m v_B */
    const flight_mat3 m = {{{x.x, y.x, z.x}, {x.y, y.y, z.y}, {x.z, y.z, z.z}}};
    *target_j = flight_quat_from_matrix(&m);
    return 1;
}

/* Rotation vector that turns body +X onto the Sun; antiparallel turns about body Z, the axis of
 * the thesis's nadir-to-Sun manoeuvre (Fig 6.24). */
static int sun_pointing_error(flight_vec3 sun_b, flight_vec3* error_b) {
    const flight_vec3 x = flight_vec3_make(1, 0, 0);
    if (!flight_vec3_normalize(&sun_b)) return 0;
    flight_vec3 axis = flight_vec3_cross(x, sun_b);
    const flight_real angle = flight_vec3_angle(x, sun_b);
    if (!flight_vec3_normalize(&axis)) axis = flight_vec3_make(0, 0, 1);
    *error_b = flight_vec3_scale(axis, angle);
    return 1;
}

void attitude_control_step(const attitude_control_params* params,
                           const attitude_control_inputs* inputs,
                           attitude_control_outputs* outputs) {
    flight_vec3 error = flight_vec3_make(0, 0, 0);
    flight_vec3 reference_rate_b = flight_vec3_make(0, 0, 0);
    int active = 0;

    if (params->mode == CTRL_MODE_SUN_POINTING) {
        active = inputs->sun_valid && sun_pointing_error(inputs->sun_b, &error);
    } else if ((params->mode == CTRL_MODE_NOMINAL || params->mode == CTRL_MODE_INERTIAL) &&
               inputs->attitude_valid && flight_quat_is_valid(inputs->attitude_j)) {
        const flight_quat attitude = flight_quat_normalized(inputs->attitude_j);
        flight_quat target = params->target_j;
        if (params->mode == CTRL_MODE_NOMINAL) {
            active = inputs->navigation_valid &&
                     attitude_control_nadir_target(inputs->position_j, inputs->velocity_j, &target);
            if (active) {
                /* the nadir frame turns at h / r^2 about the orbit normal */
                const flight_real r2 = flight_vec3_dot(inputs->position_j, inputs->position_j);
                const flight_vec3 rate_j = flight_vec3_scale(
                    flight_vec3_cross(inputs->position_j, inputs->velocity_j), FLIGHT_C(1) / r2);
                reference_rate_b = flight_quat_rotate(flight_quat_conjugate(attitude), rate_j);
            }
        } else {
            active = flight_quat_is_valid(target);
            target = flight_quat_normalized(target);
        }
        if (active) {
            const flight_quat to_target =
                flight_quat_multiply(flight_quat_conjugate(attitude), target);
            error = flight_quat_to_rotation_vector(to_target);
        }
    }

    flight_vec3 torque = flight_vec3_make(0, 0, 0);
    if (active) {
        torque = flight_vec3_scale(error, params->kp);
        if (inputs->rate_valid && flight_vec3_is_finite(inputs->rate_b)) {
            const flight_vec3 rate_error = flight_vec3_sub(inputs->rate_b, reference_rate_b);
            torque = flight_vec3_sub(torque, flight_vec3_scale(rate_error, params->kd));
        }
        const flight_real norm = flight_vec3_norm(torque);
        if (params->torque_limit > 0 && norm > params->torque_limit) {
            torque = flight_vec3_scale(torque, params->torque_limit / norm);
        }
    }
    outputs->torque_b = torque;
    outputs->error_b = error;
    outputs->pointing_error = flight_vec3_norm(error);
    outputs->active = active;
}
