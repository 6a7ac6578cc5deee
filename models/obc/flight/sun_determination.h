/* Sun determination from coarse Sun sensor currents (thesis 6.1.4, after Lopes et al. 2011).
 *
 * Each sensor follows the cosine law I_i = I_max (n_i . s) while the Sun is in front of it, so the
 * lit sensors give the linear system N s = y with y_i = I_i / I_max; its least-squares solution
 * s = (N^T N)^-1 N^T y, normalised, is the Sun direction in the body frame. A sensor counts as lit
 * when its current exceeds a threshold and the elevation of the Sun over its plane, asin(y_i),
 * reaches the minimum elevation mask (grazing light is noisy on real sensors).
 *
 * With fewer than three lit sensors N^T N is singular; the algorithm still answers, as the
 * thesis's does: two sensors give the minimum-norm solution in the plane of their normals, one
 * gives its own boresight. These answers are the degraded cases the thesis studies. With no lit
 * sensor the output is invalid and the last vector is kept. */
#ifndef LEME_FLIGHT_SUN_DETERMINATION_H
#define LEME_FLIGHT_SUN_DETERMINATION_H

#include "flight_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SUN_DET_SENSOR_COUNT 8

typedef struct {
    flight_vec3 boresight_b[SUN_DET_SENSOR_COUNT]; /* sensor normals, body frame (any length) */
    flight_real max_current;                       /* mA at normal incidence */
    flight_real current_threshold;                 /* mA: below it a sensor is dark */
    flight_real min_elevation;                     /* rad: elevation mask over each sensor plane */
} sun_det_params;

typedef struct {
    flight_real current[SUN_DET_SENSOR_COUNT]; /* mA */
} sun_det_inputs;

typedef struct {
    flight_vec3 sun_b; /* last determined unit Sun vector, kept while no sensor is lit */
} sun_det_state;

typedef struct {
    flight_vec3 sun_b; /* unit vector to the Sun, body frame */
    int valid;         /* a determination was made this cycle */
    int sensors_used;  /* lit sensors that entered the solution */
} sun_det_outputs;

void sun_det_init(sun_det_state* state);
void sun_det_step(const sun_det_params* params, const sun_det_inputs* inputs, sun_det_state* state,
                  sun_det_outputs* outputs);

#ifdef __cplusplus
}
#endif

#endif
