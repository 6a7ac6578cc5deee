#include "obc_app.h"

#include <string.h>

#include "models/obc/flight/attitude_control.h"

/* The SVF models' parameters (models/obc/sun_det.h, controller.h and scenarios/common/obsw.leme),
 * so the OBC flies the same controller in single precision. */
#define OBC_MAX_CURRENT FLIGHT_C(1.0)        /* mA */
#define OBC_CURRENT_THRESHOLD FLIGHT_C(1e-3) /* mA */
#define OBC_MIN_ELEVATION FLIGHT_C(0.0)      /* rad */
#define OBC_BAPTA_MIN_PROJECTION FLIGHT_C(1e-3)
#define OBC_KP FLIGHT_C(100.0) /* N m/rad */
#define OBC_KD FLIGHT_C(400.0) /* N m s/rad */

void obc_app_init(obc_app* app) {
    memset(app, 0, sizeof *app);
    obc_parser_init(&app->parser);
    sun_det_init(&app->sun_state);
    bapta_init(&app->array_state);
}

void obc_app_receive(obc_app* app, const uint8_t* data, size_t size) {
    while (size > 0) {
        const size_t taken = obc_parser_feed(&app->parser, data, size);
        data += taken;
        size -= taken;
        obc_frame frame;
        while (obc_parser_next(&app->parser, &frame)) {
            if (frame.type == OBC_FRAME_SENSORS && frame.count == OBC_SENS_COUNT) {
                app->sensors = frame;
                app->have_sensors = 1;
            } else if (frame.type == OBC_FRAME_NAVIGATION && frame.count == OBC_NAV_COUNT) {
                app->navigation = frame;
                app->have_navigation = 1;
            }
        }
    }
}

static void css_boresights(sun_det_params* params) {
    /* CSS1..CSS8 on the outward diagonals, in the order of models/obc/sun_det.cpp. */
    const flight_real k = FLIGHT_C(0.57735026918962576);
    for (unsigned i = 0; i < SUN_DET_SENSOR_COUNT; ++i) {
        params->boresight_b[i].x = (i & 4u) ? -k : k;
        params->boresight_b[i].y = (i & 2u) ? -k : k;
        params->boresight_b[i].z = (i & 1u) ? -k : k;
    }
}

/* Nominal (nadir) mode's references from the navigation frame: only a frame that came with
 * this cycle's sensors counts, so a stale orbit or attitude never drives the controller. */
static void navigation_inputs(obc_app* app, attitude_control_inputs* ctrl_in) {
    if (!app->have_navigation) return;
    app->have_navigation = 0;
    const float* nav = app->navigation.values;
    ctrl_in->attitude_j.x = (flight_real)nav[OBC_NAV_ATTITUDE_X];
    ctrl_in->attitude_j.y = (flight_real)nav[OBC_NAV_ATTITUDE_X + 1];
    ctrl_in->attitude_j.z = (flight_real)nav[OBC_NAV_ATTITUDE_X + 2];
    ctrl_in->attitude_j.w = (flight_real)nav[OBC_NAV_ATTITUDE_X + 3];
    ctrl_in->attitude_valid = nav[OBC_NAV_ATTITUDE_VALID] > 0.5f;
    ctrl_in->position_j.x = (flight_real)nav[OBC_NAV_POSITION_X];
    ctrl_in->position_j.y = (flight_real)nav[OBC_NAV_POSITION_X + 1];
    ctrl_in->position_j.z = (flight_real)nav[OBC_NAV_POSITION_X + 2];
    ctrl_in->velocity_j.x = (flight_real)nav[OBC_NAV_VELOCITY_X];
    ctrl_in->velocity_j.y = (flight_real)nav[OBC_NAV_VELOCITY_X + 1];
    ctrl_in->velocity_j.z = (flight_real)nav[OBC_NAV_VELOCITY_X + 2];
    ctrl_in->navigation_valid = nav[OBC_NAV_POSITION_VALID] > 0.5f;
}

size_t obc_app_cycle(obc_app* app, uint8_t* out, size_t capacity) {
    if (!app->have_sensors) {
        app->have_navigation = 0;
        return 0;
    }
    app->have_sensors = 0;
    const float* in = app->sensors.values;

    sun_det_params sun_params;
    css_boresights(&sun_params);
    sun_params.max_current = OBC_MAX_CURRENT;
    sun_params.current_threshold = OBC_CURRENT_THRESHOLD;
    sun_params.min_elevation = OBC_MIN_ELEVATION;
    sun_det_inputs sun_inputs;
    for (unsigned i = 0; i < SUN_DET_SENSOR_COUNT; ++i) {
        sun_inputs.current[i] = (flight_real)in[OBC_SENS_CSS_0 + i];
    }
    sun_det_outputs sun;
    sun_det_step(&sun_params, &sun_inputs, &app->sun_state, &sun);

    const bapta_params bapta_p = {OBC_BAPTA_MIN_PROJECTION};
    const bapta_inputs bapta_in = {sun.sun_b, sun.valid};
    bapta_outputs bapta;
    bapta_step(&bapta_p, &bapta_in, &app->array_state, &bapta);

    attitude_control_params ctrl_p;
    memset(&ctrl_p, 0, sizeof ctrl_p);
    ctrl_p.mode = (int)in[OBC_SENS_MODE];
    ctrl_p.kp = OBC_KP;
    ctrl_p.kd = OBC_KD;
    ctrl_p.target_j.w = FLIGHT_C(1.0);
    attitude_control_inputs ctrl_in;
    memset(&ctrl_in, 0, sizeof ctrl_in);
    ctrl_in.sun_b = sun.sun_b;
    ctrl_in.sun_valid = sun.valid;
    ctrl_in.attitude_j.w = FLIGHT_C(1.0);
    ctrl_in.rate_b.x = (flight_real)in[OBC_SENS_RATE_X];
    ctrl_in.rate_b.y = (flight_real)in[OBC_SENS_RATE_X + 1];
    ctrl_in.rate_b.z = (flight_real)in[OBC_SENS_RATE_X + 2];
    ctrl_in.rate_valid = in[OBC_SENS_RATE_VALID] > 0.5f;
    navigation_inputs(app, &ctrl_in);
    attitude_control_outputs ctrl;
    attitude_control_step(&ctrl_p, &ctrl_in, &ctrl);

    app->cycles += 1;
    obc_frame reply;
    memset(&reply, 0, sizeof reply);
    reply.type = OBC_FRAME_COMMANDS;
    reply.sequence = app->sequence++;
    reply.time_ns = app->sensors.time_ns;
    reply.count = OBC_CMD_COUNT;
    reply.values[OBC_CMD_TORQUE_X] = (float)ctrl.torque_b.x;
    reply.values[OBC_CMD_TORQUE_X + 1] = (float)ctrl.torque_b.y;
    reply.values[OBC_CMD_TORQUE_X + 2] = (float)ctrl.torque_b.z;
    reply.values[OBC_CMD_ARRAY_ANGLE] = (float)bapta.commanded_angle;
    reply.values[OBC_CMD_POINTING_ERROR] = (float)ctrl.pointing_error;
    reply.values[OBC_CMD_SUN_VALID] = sun.valid ? 1.0f : 0.0f;
    reply.values[OBC_CMD_CYCLE] = (float)app->cycles;
    reply.values[OBC_CMD_ANSWERED_SEQ] = (float)app->sensors.sequence;
    return obc_frame_encode(&reply, out, capacity);
}
