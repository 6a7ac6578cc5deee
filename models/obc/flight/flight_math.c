#include "flight_math.h"

#include <tgmath.h>

/* Shorter than this a vector has no usable direction (unit-free: inputs are directions or
 * fields whose scale is far above it). */
#define FLIGHT_TINY FLIGHT_C(1e-30)

flight_vec3 flight_vec3_make(flight_real x, flight_real y, flight_real z) {
    flight_vec3 v = {x, y, z};
    return v;
}

flight_vec3 flight_vec3_add(flight_vec3 a, flight_vec3 b) {
    return flight_vec3_make(a.x + b.x, a.y + b.y, a.z + b.z);
}

flight_vec3 flight_vec3_sub(flight_vec3 a, flight_vec3 b) {
    return flight_vec3_make(a.x - b.x, a.y - b.y, a.z - b.z);
}

flight_vec3 flight_vec3_scale(flight_vec3 a, flight_real s) {
    return flight_vec3_make(a.x * s, a.y * s, a.z * s);
}

flight_real flight_vec3_dot(flight_vec3 a, flight_vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

flight_vec3 flight_vec3_cross(flight_vec3 a, flight_vec3 b) {
    return flight_vec3_make(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

flight_real flight_vec3_norm(flight_vec3 a) { return sqrt(flight_vec3_dot(a, a)); }

int flight_vec3_normalize(flight_vec3* a) {
    const flight_real n = flight_vec3_norm(*a);
    if (!(n > FLIGHT_TINY) || !isfinite(n)) return 0;
    *a = flight_vec3_scale(*a, FLIGHT_C(1) / n);
    return 1;
}

flight_real flight_vec3_angle(flight_vec3 a, flight_vec3 b) {
    return atan2(flight_vec3_norm(flight_vec3_cross(a, b)), flight_vec3_dot(a, b));
}

int flight_vec3_is_finite(flight_vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

flight_quat flight_quat_identity(void) {
    flight_quat q = {0, 0, 0, 1};
    return q;
}

flight_quat flight_quat_multiply(flight_quat a, flight_quat b) {
    flight_quat q;
    q.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    q.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
    q.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
    q.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
    return q;
}

flight_quat flight_quat_conjugate(flight_quat q) {
    flight_quat c = {-q.x, -q.y, -q.z, q.w};
    return c;
}

flight_real flight_quat_norm(flight_quat q) {
    return sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
}

int flight_quat_is_valid(flight_quat q) {
    const flight_real n = flight_quat_norm(q);
    return isfinite(n) && n > FLIGHT_C(0.9) && n < FLIGHT_C(1.1);
}

flight_quat flight_quat_normalized(flight_quat q) {
    const flight_real n = flight_quat_norm(q);
    if (!(n > FLIGHT_TINY)) return flight_quat_identity();
    const flight_real s = FLIGHT_C(1) / n;
    flight_quat u = {q.x * s, q.y * s, q.z * s, q.w * s};
    return u;
}

flight_vec3 flight_quat_rotate(flight_quat q, flight_vec3 v) {
    /* v + 2 w (u x v) + 2 u x (u x v), u the vector part */
    const flight_vec3 u = flight_vec3_make(q.x, q.y, q.z);
    const flight_vec3 t = flight_vec3_scale(flight_vec3_cross(u, v), FLIGHT_C(2));
    return flight_vec3_add(flight_vec3_add(v, flight_vec3_scale(t, q.w)), flight_vec3_cross(u, t));
}

flight_quat flight_quat_from_rotation_vector(flight_vec3 r) {
    const flight_real angle = flight_vec3_norm(r);
    const flight_real half = FLIGHT_C(0.5) * angle;
    /* sin(half)/angle, with its limit 1/2 for tiny angles */
    const flight_real k =
        angle > FLIGHT_C(1e-6) ? sin(half) / angle : FLIGHT_C(0.5) - angle * angle / FLIGHT_C(48);
    flight_quat q = {r.x * k, r.y * k, r.z * k, cos(half)};
    return q;
}

flight_vec3 flight_quat_to_rotation_vector(flight_quat q) {
    /* q and -q are the same rotation: take the one with w >= 0, the shorter way round */
    const flight_real sign = q.w < 0 ? FLIGHT_C(-1) : FLIGHT_C(1);
    const flight_vec3 u = flight_vec3_make(sign * q.x, sign * q.y, sign * q.z);
    const flight_real s = flight_vec3_norm(u);
    const flight_real w = sign * q.w;
    if (!(s > FLIGHT_TINY)) return flight_vec3_scale(u, FLIGHT_C(2));
    const flight_real angle = FLIGHT_C(2) * atan2(s, w);
    return flight_vec3_scale(u, angle / s);
}

flight_quat flight_quat_from_matrix(const flight_mat3* rotation) {
    const flight_real(*m)[3] = rotation->m;
    const flight_real trace = m[0][0] + m[1][1] + m[2][2];
    flight_quat q;
    if (trace >= m[0][0] && trace >= m[1][1] && trace >= m[2][2]) {
        const flight_real s = FLIGHT_C(2) * sqrt(FLIGHT_C(1) + trace);
        q.w = FLIGHT_C(0.25) * s;
        q.x = (m[2][1] - m[1][2]) / s;
        q.y = (m[0][2] - m[2][0]) / s;
        q.z = (m[1][0] - m[0][1]) / s;
    } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
        const flight_real s = FLIGHT_C(2) * sqrt(FLIGHT_C(1) + m[0][0] - m[1][1] - m[2][2]);
        q.w = (m[2][1] - m[1][2]) / s;
        q.x = FLIGHT_C(0.25) * s;
        q.y = (m[0][1] + m[1][0]) / s;
        q.z = (m[0][2] + m[2][0]) / s;
    } else if (m[1][1] >= m[2][2]) {
        const flight_real s = FLIGHT_C(2) * sqrt(FLIGHT_C(1) + m[1][1] - m[0][0] - m[2][2]);
        q.w = (m[0][2] - m[2][0]) / s;
        q.x = (m[0][1] + m[1][0]) / s;
        q.y = FLIGHT_C(0.25) * s;
        q.z = (m[1][2] + m[2][1]) / s;
    } else {
        const flight_real s = FLIGHT_C(2) * sqrt(FLIGHT_C(1) + m[2][2] - m[0][0] - m[1][1]);
        q.w = (m[1][0] - m[0][1]) / s;
        q.x = (m[0][2] + m[2][0]) / s;
        q.y = (m[1][2] + m[2][1]) / s;
        q.z = FLIGHT_C(0.25) * s;
    }
    return flight_quat_normalized(q);
}

flight_real flight_wrap_two_pi(flight_real angle) {
    flight_real a = fmod(angle, FLIGHT_C(2) * FLIGHT_PI);
    if (a < 0) a += FLIGHT_C(2) * FLIGHT_PI;
    /* fmod of a tiny negative angle can round up to exactly 2 pi */
    if (a >= FLIGHT_C(2) * FLIGHT_PI) a = 0;
    return a;
}

flight_real flight_wrap_pi(flight_real angle) {
    const flight_real a = flight_wrap_two_pi(angle);
    return a > FLIGHT_PI ? a - FLIGHT_C(2) * FLIGHT_PI : a;
}
