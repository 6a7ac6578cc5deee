#include "sun_determination.h"

#include <tgmath.h>

#include "flight_math.h"

void sun_det_init(sun_det_state* state) { state->sun_b = flight_vec3_make(1, 0, 0); }

/* Solves the 3x3 symmetric system a s = b by Cramer's rule; 0 when a is near singular. */
static int solve3(const flight_mat3* normal, flight_vec3 b, flight_vec3* s) {
    const flight_real(*a)[3] = normal->m;
    const flight_vec3 c0 = flight_vec3_make(a[0][0], a[1][0], a[2][0]);
    const flight_vec3 c1 = flight_vec3_make(a[0][1], a[1][1], a[2][1]);
    const flight_vec3 c2 = flight_vec3_make(a[0][2], a[1][2], a[2][2]);
    const flight_real det = flight_vec3_dot(c0, flight_vec3_cross(c1, c2));
    /* unit normals: det is the squared volume they span, O(1) when well spread */
    if (!(fabs(det) > FLIGHT_C(1e-6))) return 0;
    s->x = flight_vec3_dot(b, flight_vec3_cross(c1, c2)) / det;
    s->y = flight_vec3_dot(c0, flight_vec3_cross(b, c2)) / det;
    s->z = flight_vec3_dot(c0, flight_vec3_cross(c1, b)) / det;
    return 1;
}

/* Minimum-norm solution of n1.s = y1, n2.s = y2: s = c1 n1 + c2 n2 with the 2x2 Gram system. */
static flight_vec3 two_sensor_solution(flight_vec3 n1, flight_real y1, flight_vec3 n2,
                                       flight_real y2) {
    const flight_real g = flight_vec3_dot(n1, n2);
    const flight_real det = FLIGHT_C(1) - g * g;
    if (!(det > FLIGHT_C(1e-6))) {
        return flight_vec3_add(flight_vec3_scale(n1, y1), flight_vec3_scale(n2, y2));
    }
    const flight_real c1 = (y1 - g * y2) / det;
    const flight_real c2 = (y2 - g * y1) / det;
    return flight_vec3_add(flight_vec3_scale(n1, c1), flight_vec3_scale(n2, c2));
}

void sun_det_step(const sun_det_params* params, const sun_det_inputs* inputs, sun_det_state* state,
                  sun_det_outputs* outputs) {
    flight_vec3 normal[SUN_DET_SENSOR_COUNT];
    flight_real ratio[SUN_DET_SENSOR_COUNT];
    int lit = 0;
    const flight_real min_ratio = sin(params->min_elevation);
    if (params->max_current > 0) {
        for (int i = 0; i < SUN_DET_SENSOR_COUNT; ++i) {
            flight_vec3 n = params->boresight_b[i];
            const flight_real current = inputs->current[i];
            if (!isfinite(current) || !(current > params->current_threshold)) continue;
            const flight_real y = current / params->max_current;
            if (y < min_ratio || !flight_vec3_normalize(&n)) continue;
            normal[lit] = n;
            ratio[lit] = y;
            ++lit;
        }
    }

    flight_vec3 sun = flight_vec3_make(0, 0, 0);
    int solved = 0;
    if (lit >= 3) {
        flight_mat3 a = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
        flight_vec3 b = flight_vec3_make(0, 0, 0);
        for (int k = 0; k < lit; ++k) {
            const flight_real n[3] = {normal[k].x, normal[k].y, normal[k].z};
            for (int r = 0; r < 3; ++r) {
                for (int c = 0; c < 3; ++c) a.m[r][c] += n[r] * n[c];
            }
            b = flight_vec3_add(b, flight_vec3_scale(normal[k], ratio[k]));
        }
        solved = solve3(&a, b, &sun);
    }
    if (!solved && lit >= 2) {
        /* two sensors, or more in a degenerate (coplanar) layout: the two brightest */
        int first = 0;
        int second = 1;
        if (ratio[second] > ratio[first]) {
            first = 1;
            second = 0;
        }
        for (int k = 2; k < lit; ++k) {
            if (ratio[k] > ratio[first]) {
                second = first;
                first = k;
            } else if (ratio[k] > ratio[second]) {
                second = k;
            }
        }
        sun = two_sensor_solution(normal[first], ratio[first], normal[second], ratio[second]);
        solved = 1;
    }
    if (!solved && lit == 1) {
        sun = normal[0];
        solved = 1;
    }

    outputs->sensors_used = lit;
    outputs->valid = solved && flight_vec3_normalize(&sun);
    if (outputs->valid) state->sun_b = sun;
    outputs->sun_b = state->sun_b;
}
