/* The scalar and geometric types of the flight software core. Plain C11, no kernel types, so the
 * same sources build into the simulator (the SVF, with FLIGHT_REAL=double), a host program and
 * Cortex-M4F firmware (float: the FPU is single precision). */
#ifndef LEME_FLIGHT_TYPES_H
#define LEME_FLIGHT_TYPES_H

#ifndef FLIGHT_REAL
#define FLIGHT_REAL float
#endif
typedef FLIGHT_REAL flight_real;

/* A literal in the working precision, so float builds never promote to double. */
#define FLIGHT_C(x) ((flight_real)(x))
#define FLIGHT_PI FLIGHT_C(3.14159265358979323846)

typedef struct {
    flight_real x, y, z;
} flight_vec3;

/* Hamilton quaternion x, y, z, w (the simulator's order). An attitude q turns body vectors into
 * the reference frame: v_ref = q v_body q*. */
typedef struct {
    flight_real x, y, z, w;
} flight_quat;

/* A 3x3 matrix, row-major: m[row][column]. */
typedef struct {
    flight_real m[3][3];
} flight_mat3;

#endif
