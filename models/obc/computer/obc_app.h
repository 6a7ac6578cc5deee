/* The on-board computer's application, the same in leme-obc and in the Cortex-M4F firmware: it
 * keeps the latest sensor frame and, once per control cycle on the OBC's own clock, runs the
 * flight core (Sun determination, solar array pointing, attitude control) on it and answers with
 * one command frame. Between cycles the commands do not change: the staircase torque of thesis
 * Fig 6.41. Plain C11, no I/O: the host program and the firmware move the bytes. */
#ifndef LEME_OBC_APP_H
#define LEME_OBC_APP_H

#include <stddef.h>
#include <stdint.h>

#include "models/obc/flight/bapta_control.h"
#include "models/obc/flight/sun_determination.h"
#include "models/obc/link/obc_frame.h"
#include "models/obc/link/obc_parser.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    obc_parser parser;
    obc_frame sensors;    /* the latest sensor frame */
    int have_sensors;     /* a sensor frame arrived since the last cycle used one */
    obc_frame navigation; /* the latest navigation frame (nominal mode) */
    int have_navigation;  /* one arrived since the last cycle: the nadir references are fresh */
    sun_det_state sun_state;
    bapta_state array_state;
    uint32_t cycles;
    uint16_t sequence; /* of the command frames */
} obc_app;

void obc_app_init(obc_app* app);
/* Bytes received from the simulator. */
void obc_app_receive(obc_app* app, const uint8_t* data, size_t size);
/* One control cycle. Writes the command frame into `out` and returns its size; 0 (nothing to
 * send) while no sensor frame has arrived since the previous cycle, so a silent simulator gets
 * no stale answers. */
size_t obc_app_cycle(obc_app* app, uint8_t* out, size_t capacity);

#ifdef __cplusplus
}
#endif

#endif
