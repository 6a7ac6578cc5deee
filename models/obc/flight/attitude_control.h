/* PD attitude control with the four modes of thesis 6.1.4:
 *   0 stand-by       no torque;
 *   1 Sun pointing   body +X to the determined Sun;
 *   2 nominal        body +Z to nadir and +X along the velocity (from the navigation fix), while
 *                    following the orbital rate;
 *   3 inertial       to the operator's target quaternion.
 * The error is the rotation vector e (body frame) from the current to the target attitude, and
 * the torque T = Kp e - Kd (w - w_ref); a positive torque limit scales T down to that norm, as the
 * thesis's controller limited the torque applied to the plant. */
#ifndef LEME_FLIGHT_ATTITUDE_CONTROL_H
#define LEME_FLIGHT_ATTITUDE_CONTROL_H

#include "flight_types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    CTRL_MODE_STANDBY = 0,
    CTRL_MODE_SUN_POINTING = 1,
    CTRL_MODE_NOMINAL = 2,
    CTRL_MODE_INERTIAL = 3
} ctrl_mode;

typedef struct {
    int mode;                 /* ctrl_mode */
    flight_real kp;           /* N m / rad */
    flight_real kd;           /* N m s / rad */
    flight_real torque_limit; /* N m on the torque norm; 0: unlimited */
    flight_quat target_j;     /* inertial mode: body attitude relative to J2000 */
} attitude_control_params;

typedef struct {
    flight_vec3 sun_b; /* determined Sun, body frame */
    int sun_valid;
    flight_quat attitude_j; /* determined attitude, body relative to J2000 */
    int attitude_valid;
    flight_vec3 rate_b; /* measured body rate, rad/s */
    int rate_valid;
    flight_vec3 position_j; /* navigation fix, J2000, m and m/s */
    flight_vec3 velocity_j;
    int navigation_valid;
} attitude_control_inputs;

typedef struct {
    flight_vec3 torque_b;       /* commanded torque, body frame, N m */
    flight_vec3 error_b;        /* rotation vector current -> target, body frame, rad */
    flight_real pointing_error; /* |error_b|, rad */
    int active;                 /* the mode had its references and commanded a torque */
} attitude_control_outputs;

/* The nadir-pointing attitude (body relative to J2000) at a position and velocity; 0 when they
 * are degenerate (zero or parallel). */
int attitude_control_nadir_target(flight_vec3 position_j, flight_vec3 velocity_j,
                                  flight_quat* target_j);

void attitude_control_step(const attitude_control_params* params,
                           const attitude_control_inputs* inputs,
                           attitude_control_outputs* outputs);

#ifdef __cplusplus
}
#endif

#endif
