/* Attitude determination in the mode the FDIR commands (thesis 6.4.1, Fig 6.15):
 *   0 NONE   no determination;
 *   1 STR    the star tracker's quaternion;
 *   2 TRIAD  from the determined Sun (primary) and the measured magnetic field, against their
 *            J2000 references (Sun ephemeris, geomagnetic model);
 *   3 GYRO   the last valid quaternion propagated with the measured body rate.
 * q_init, the last valid quaternion, is refreshed by every valid determination (propagation
 * included); [0,0,0,0] marks it invalid, and then GYRO cannot run. When the commanded source has
 * no usable sample in a cycle (a failure the FDIR has not yet confirmed), the cycle coasts on the
 * gyro from q_init, as an on-board estimator would. */
#ifndef LEME_FLIGHT_ATTITUDE_DETERMINATION_H
#define LEME_FLIGHT_ATTITUDE_DETERMINATION_H

#include "flight_types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    ATTDET_MODE_NONE = 0,
    ATTDET_MODE_STR = 1,
    ATTDET_MODE_TRIAD = 2,
    ATTDET_MODE_GYRO = 3
} attdet_mode;

typedef struct {
    flight_real min_triad_angle; /* rad: Sun and field closer than this give no TRIAD */
} attdet_params;

typedef struct {
    int mode_command; /* attdet_mode, from the FDIR */
    flight_quat str_attitude_j;
    int str_valid;
    flight_vec3 mag_field_b; /* measured, body frame (any unit) */
    int mag_valid;
    flight_vec3 mag_reference_j; /* model field, J2000 (same unit) */
    flight_vec3 sun_b;           /* determined Sun, body frame */
    int sun_valid;
    flight_vec3 sun_reference_j; /* Sun direction, J2000 */
    flight_vec3 rate_b;          /* measured body rate, rad/s */
    int rate_valid;
    flight_real dt; /* s since the previous cycle */
} attdet_inputs;

typedef struct {
    flight_quat q_init; /* last valid attitude, body relative to J2000; [0,0,0,0]: none */
} attdet_state;

typedef struct {
    flight_quat attitude_j; /* body relative to J2000 (q_init when not valid) */
    int valid;              /* determined this cycle */
    int mode;               /* the mode in force */
} attdet_outputs;

void attdet_init(attdet_state* state);
/* TRIAD: the attitude that turns the body pair (s_b, m_b) onto the reference pair (s_j, m_j),
 * exact on the first vector. 0 when either is zero or they are within min_angle of parallel. */
int attdet_triad(flight_vec3 s_b, flight_vec3 m_b, flight_vec3 s_j, flight_vec3 m_j,
                 flight_real min_angle, flight_quat* attitude_j);
/* q(t + dt) = q (x) exp(w dt / 2) for a body rate w held over dt. */
flight_quat attdet_propagate(flight_quat attitude_j, flight_vec3 rate_b, flight_real dt);
void attdet_step(const attdet_params* params, const attdet_inputs* inputs, attdet_state* state,
                 attdet_outputs* outputs);

#ifdef __cplusplus
}
#endif

#endif
