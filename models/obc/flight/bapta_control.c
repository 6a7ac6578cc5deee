#include "bapta_control.h"

#include <tgmath.h>

#include "flight_math.h"

void bapta_init(bapta_state* state) { state->commanded_angle = 0; }

void bapta_step(const bapta_params* params, const bapta_inputs* inputs, bapta_state* state,
                bapta_outputs* outputs) {
    const flight_vec3 s = inputs->sun_b;
    if (inputs->sun_valid && flight_vec3_is_finite(s)) {
        const flight_real projection = sqrt(s.x * s.x + s.z * s.z);
        if (projection > params->min_projection * flight_vec3_norm(s)) {
            state->commanded_angle = flight_wrap_two_pi(atan2(-s.z, s.x));
        }
    }
    outputs->commanded_angle = state->commanded_angle;
}
