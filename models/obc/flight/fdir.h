/* FDIR rules checked once a second (thesis 6.4.1), each through an fdir_counter:
 *   - pointing: the control error (angle to the target attitude) over a limit, while the
 *     controller has a target;
 *   - solar arrays: the wing does not follow its command. The FDIR keeps, per wing, the angle a
 *     healthy drive would have reached (the expected angle: from the angle measured at boot,
 *     turning towards the command at the drive's rate, the shortest way); a check errs when the
 *     measured angle is more than a limit from it. Once the expected angle has reached the
 *     command this is "commanded and measured differ by more than the limit"; while the wing
 *     slews within its rate towards a new command it is no error, while a wing that stays put
 *     (stuck drive, forced angle) or turns slower than the rate is;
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
    flight_real sag_rate;             /* rad/s: the drive's turn rate the expected angles follow */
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
    flight_quat q_init;  /* attitude determination's last valid quaternion */
    flight_real elapsed; /* s since the previous check (the expected angles move by rate * it) */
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
    /* rad in [0, 2 pi): where a healthy wing would be; fdir_init leaves 0, the caller seeds them
     * with the measured angles at boot */
    flight_real sag1_expected;
    flight_real sag2_expected;
} fdir_state;

typedef struct {
    flight_real beta_angle; /* rad, last determined (held while it cannot be) */
    int attdet_mode;        /* attdet_mode commanded */
    int attdet_fault;       /* the fault tree's top event: no determination possible */
} fdir_outputs;

void fdir_init(fdir_state* state);
/* Moves the expected wing angles to this check: each turns towards the command by at most
 * sag_rate * elapsed, the shortest way, or, when the command is within sag_angle_limit of the
 * opposite angle (where the way is ambiguous), the way the measured wing turns. Call it before
 * fdir_step, which checks the measured angles against the state's expected angles as they are
 * (so a caller may read them through an override). */
void fdir_sag_follow(const fdir_params* params, const fdir_inputs* inputs, fdir_state* state);
/* The attitude determination mode the fault tree allows (attdet_mode). */
int fdir_select_attdet_mode(int str_ok, int mgm_ok, int sun_ok, int q_init_ok, int gyro_ok);
/* One check: every rule's counter, the beta angle and the fault tree (after fdir_sag_follow). */
void fdir_step(const fdir_params* params, const fdir_inputs* inputs, fdir_state* state,
               fdir_outputs* outputs);

#ifdef __cplusplus
}
#endif

#endif
