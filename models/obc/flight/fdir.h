/* FDIR rules checked once a second (thesis 6.4.1), each through an fdir_counter:
 *   - pointing: the control error (angle to the target attitude) over a limit, while the
 *     controller has a target;
 *   - solar arrays: commanded and measured wing angle differ by more than a limit;
 *   - Sun / beta coherence, in nominal (nadir) mode with the Sun determined: the determined Sun's
 *     angle to the body XZ plane, where the wing normals turn, is the beta angle, which a nadir
 *     pointing spacecraft on its nominal orbit keeps under a limit (30 deg in the thesis);
 *   - equipment health: STR, MGM, gyro and CSS validity flags.
 * A rule that does not apply in a cycle (no target, no Sun, eclipse) leaves its counter as it is.
 * From the confirmed faults and the conditions (eclipse, q_init) the attitude determination mode
 * follows the fault tree of Fig 6.14, whose top event is
 *   STR and (MGM or (Eclipse or CSS)) and (Qinit or Gyro)        (failed = true):
 * STR when the star tracker works, else TRIAD when the magnetometer and the Sun (lit, CSS healthy)
 * are available, else GYRO when a valid q_init and the gyro are, else NONE (the top event). */
#ifndef LEME_FLIGHT_FDIR_H
#define LEME_FLIGHT_FDIR_H

#include "fdir_counter.h"
#include "flight_types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int persistence;                  /* checks in a row to raise, and to clear, a fault */
    flight_real pointing_error_limit; /* rad */
    flight_real sag_angle_limit;      /* rad */
    flight_real beta_limit;           /* rad */
} fdir_params;

typedef struct {
    int controller_mode; /* ctrl_mode */
    int controller_active;
    flight_real pointing_error;      /* rad */
    flight_real sag_commanded_angle; /* rad */
    flight_real sag1_angle;          /* rad, measured */
    flight_real sag2_angle;          /* rad, measured */
    flight_vec3 sun_b;               /* determined Sun, body frame */
    int sun_valid;
    int str_valid;
    int mgm_valid;
    int gyro_valid;
    int css_valid;
    int eclipse;
    flight_quat q_init; /* attitude determination's last valid quaternion */
} fdir_inputs;

typedef struct {
    fdir_counter pointing;
    fdir_counter sag1;
    fdir_counter sag2;
    fdir_counter beta;
    fdir_counter str;
    fdir_counter mgm;
    fdir_counter gyro;
    fdir_counter css;
} fdir_state;

typedef struct {
    flight_real beta_angle; /* rad, last determined (held while it cannot be) */
    int attdet_mode;        /* attdet_mode commanded */
    int attdet_fault;       /* the fault tree's top event: no determination possible */
} fdir_outputs;

void fdir_init(fdir_state* state);
/* The attitude determination mode the fault tree allows (attdet_mode). */
int fdir_select_attdet_mode(int str_ok, int mgm_ok, int sun_ok, int q_init_ok, int gyro_ok);
void fdir_step(const fdir_params* params, const fdir_inputs* inputs, fdir_state* state,
               fdir_outputs* outputs);

#ifdef __cplusplus
}
#endif

#endif
