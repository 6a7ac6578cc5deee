/* Solar array drive (BAPTA) pointing: the wing angle about body Y that makes the wing normal face
 * the determined Sun. The wing normal at angle a is (cos a, 0, -sin a) (see
 * models/illumination/solar_panel_geometry.h), so the best angle is atan2(-s_z, s_x): the normal
 * along the Sun's projection on the body XZ plane, which maximises the incidence cosine. */
#ifndef LEME_FLIGHT_BAPTA_CONTROL_H
#define LEME_FLIGHT_BAPTA_CONTROL_H

#include "flight_types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    /* below this length of the Sun's XZ projection (Sun near +-Y) every angle is as good: hold */
    flight_real min_projection;
} bapta_params;

typedef struct {
    flight_vec3 sun_b; /* determined Sun, body frame */
    int sun_valid;
} bapta_inputs;

typedef struct {
    flight_real commanded_angle; /* rad in [0, 2 pi), held while the Sun is unknown */
} bapta_state;

typedef struct {
    flight_real commanded_angle; /* rad in [0, 2 pi) */
} bapta_outputs;

void bapta_init(bapta_state* state);
void bapta_step(const bapta_params* params, const bapta_inputs* inputs, bapta_state* state,
                bapta_outputs* outputs);

#ifdef __cplusplus
}
#endif

#endif
