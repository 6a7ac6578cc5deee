/* Vector and quaternion algebra shared by the flight algorithms. */
#ifndef LEME_FLIGHT_MATH_H
#define LEME_FLIGHT_MATH_H

#include "flight_types.h"

#ifdef __cplusplus
extern "C" {
#endif

flight_vec3 flight_vec3_make(flight_real x, flight_real y, flight_real z);
flight_vec3 flight_vec3_add(flight_vec3 a, flight_vec3 b);
flight_vec3 flight_vec3_sub(flight_vec3 a, flight_vec3 b);
flight_vec3 flight_vec3_scale(flight_vec3 a, flight_real s);
flight_real flight_vec3_dot(flight_vec3 a, flight_vec3 b);
flight_vec3 flight_vec3_cross(flight_vec3 a, flight_vec3 b);
flight_real flight_vec3_norm(flight_vec3 a);
/* The unit vector along a; returns 0 (and a unchanged) when a is too short to have a direction. */
int flight_vec3_normalize(flight_vec3* a);
/* Angle between two vectors of any length, accurate near 0 and pi. */
flight_real flight_vec3_angle(flight_vec3 a, flight_vec3 b);
int flight_vec3_is_finite(flight_vec3 a);

flight_quat flight_quat_identity(void);
flight_quat flight_quat_multiply(flight_quat a, flight_quat b);
flight_quat flight_quat_conjugate(flight_quat q);
flight_real flight_quat_norm(flight_quat q);
/* A usable attitude: finite and of norm near 1 ([0,0,0,0] marks "no quaternion"). */
int flight_quat_is_valid(flight_quat q);
flight_quat flight_quat_normalized(flight_quat q);
/* q v q*: a body vector into the reference frame when q is the attitude. */
flight_vec3 flight_quat_rotate(flight_quat q, flight_vec3 v);
/* The rotation of angle |r| about r/|r| (exact exponential map). */
flight_quat flight_quat_from_rotation_vector(flight_vec3 r);
/* The shortest rotation vector of q (angle in [0, pi] times the unit axis). */
flight_vec3 flight_quat_to_rotation_vector(flight_quat q);
/* From the rotation matrix (v_ref = m v_body), Shepperd's method. */
flight_quat flight_quat_from_matrix(const flight_mat3* rotation);

/* An angle into [0, 2 pi) and into (-pi, pi]. */
flight_real flight_wrap_two_pi(flight_real angle);
flight_real flight_wrap_pi(flight_real angle);

#ifdef __cplusplus
}
#endif

#endif
