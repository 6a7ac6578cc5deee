/* The frames of the simulator <-> on-board computer serial protocol (docs/obc-protocol.md).
 *
 *   offset  size  field
 *   0       2     sync 0xEB 0x90
 *   2       1     type (OBC_FRAME_SENSORS, OBC_FRAME_COMMANDS, OBC_FRAME_NAVIGATION)
 *   3       2     sequence number, wraps at 65535
 *   5       1     payload length in bytes, a multiple of 4, at most OBC_MAX_PAYLOAD
 *   6       8     simulation time, integer nanoseconds
 *   14      n     payload: little-endian IEEE 754 float32 values
 *   14+n    2     CRC-16/CCITT-FALSE of bytes 2 .. 13+n (type to payload)
 * Every multi-byte field is little-endian. */
#ifndef LEME_OBC_FRAME_H
#define LEME_OBC_FRAME_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define OBC_SYNC0 0xEBu
#define OBC_SYNC1 0x90u
#define OBC_HEADER_SIZE 14u
#define OBC_CRC_SIZE 2u
#define OBC_MAX_VALUES 16u
#define OBC_MAX_PAYLOAD (4u * OBC_MAX_VALUES)
#define OBC_FRAME_MAX (OBC_HEADER_SIZE + OBC_MAX_PAYLOAD + OBC_CRC_SIZE)

typedef enum {
    OBC_FRAME_SENSORS = 0x01,
    OBC_FRAME_COMMANDS = 0x02,
    OBC_FRAME_NAVIGATION = 0x03
} obc_frame_type;

/* Sensor frame payload, simulator -> OBC. */
enum {
    OBC_SENS_MODE = 0,       /* commanded controller mode (ctrl_mode) */
    OBC_SENS_RATE_VALID = 1, /* 1: the gyro rate is usable */
    OBC_SENS_RATE_X = 2,     /* gyro rate, body frame, rad/s: x, y, z */
    OBC_SENS_CSS_0 = 5,      /* CSS1..CSS8 currents, mA */
    OBC_SENS_COUNT = 13
};

/* Navigation frame payload, simulator -> OBC, sent just before the sensor frame while the mode
 * is nominal (nadir pointing needs the attitude and the orbit, thesis 6.8). */
enum {
    OBC_NAV_ATTITUDE_VALID = 0, /* 1: the star tracker attitude is usable */
    OBC_NAV_ATTITUDE_X = 1,     /* attitude x, y, z, w: body relative to J2000 */
    OBC_NAV_POSITION_VALID = 5, /* 1: the GPS fix is usable */
    OBC_NAV_POSITION_X = 6,     /* position, J2000, m: x, y, z */
    OBC_NAV_VELOCITY_X = 9,     /* velocity, J2000, m/s: x, y, z */
    OBC_NAV_COUNT = 12
};

/* Command frame payload, OBC -> simulator. */
enum {
    OBC_CMD_TORQUE_X = 0,       /* commanded torque, body frame, N m: x, y, z */
    OBC_CMD_ARRAY_ANGLE = 3,    /* solar array commanded angle, rad */
    OBC_CMD_POINTING_ERROR = 4, /* controller pointing error, rad */
    OBC_CMD_SUN_VALID = 5,      /* 1: the Sun determination was valid this cycle */
    OBC_CMD_CYCLE = 6,          /* OBC cycles since boot (exact up to 2^24) */
    OBC_CMD_ANSWERED_SEQ = 7,   /* sequence number of the sensor frame the commands used */
    OBC_CMD_COUNT = 8
};

typedef struct {
    uint8_t type;
    uint16_t sequence;
    uint64_t time_ns; /* sensors: the sample's time; commands: the time of the sensors used */
    uint8_t count;    /* payload values */
    float values[OBC_MAX_VALUES];
} obc_frame;

/* Writes the frame; returns its size, or 0 when it does not fit in `capacity` or has more than
 * OBC_MAX_VALUES values. */
size_t obc_frame_encode(const obc_frame* frame, uint8_t* out, size_t capacity);

/* Reads one complete frame whose sync, length and CRC have been checked (obc_parser). */
void obc_frame_decode(const uint8_t* bytes, obc_frame* frame);

#ifdef __cplusplus
}
#endif

#endif
