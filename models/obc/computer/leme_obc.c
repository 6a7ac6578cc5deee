/* leme-obc: the on-board computer as a host program (thesis 6.1.4's external OBC, without the
 * board). It runs the single-precision flight core (obc_app.c) at its own cycle on its own clock
 * (CLOCK_MONOTONIC) and speaks the protocol of docs/obc-protocol.md on a serial device, a
 * pseudo-terminal in the tests.
 *
 *   leme-obc --device PATH [--baud N] [--cycle SECONDS]
 */
#define _DEFAULT_SOURCE /* cfmakeraw, CRTSCTS */

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "obc_app.h"

static volatile sig_atomic_t g_stop = 0;

static void on_signal(int signal_number) {
    (void)signal_number;
    g_stop = 1;
}

static double now_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int baud_constant(long baud, speed_t* out) {
    static const struct {
        long baud;
        speed_t constant;
    } table[] = {{9600, B9600},     {19200, B19200},   {38400, B38400},   {57600, B57600},
                 {115200, B115200}, {230400, B230400}, {460800, B460800}, {921600, B921600}};
    for (size_t i = 0; i < sizeof table / sizeof table[0]; ++i) {
        if (table[i].baud == baud) {
            *out = table[i].constant;
            return 1;
        }
    }
    return 0;
}

/* Raw 8N1, no flow control: the protocol frames carry their own sync and CRC. */
static int open_device(const char* path, speed_t speed) {
    const int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) {
        fprintf(stderr, "leme-obc: cannot open %s: %s\n", path, strerror(errno));
        return -1;
    }
    struct termios tio;
    if (tcgetattr(fd, &tio) != 0) {
        fprintf(stderr, "leme-obc: %s is not a serial device: %s\n", path, strerror(errno));
        close(fd);
        return -1;
    }
    cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    tio.c_cflag &= (tcflag_t) ~(CSTOPB | PARENB | CRTSCTS);
    cfsetispeed(&tio, speed);
    cfsetospeed(&tio, speed);
    if (tcsetattr(fd, TCSANOW, &tio) != 0) {
        fprintf(stderr, "leme-obc: cannot configure %s: %s\n", path, strerror(errno));
        close(fd);
        return -1;
    }
    tcflush(fd, TCIOFLUSH); /* a restarted OBC does not act on bytes queued while it was down */
    return fd;
}

static int write_all(int fd, const uint8_t* data, size_t size) {
    while (size > 0) {
        const ssize_t n = write(fd, data, size);
        if (n < 0) {
            if (errno == EAGAIN || errno == EINTR) {
                struct pollfd p = {fd, POLLOUT, 0};
                poll(&p, 1, 100);
                continue;
            }
            return -1;
        }
        data += n;
        size -= (size_t)n;
    }
    return 0;
}

static void usage(void) {
    fprintf(stderr, "usage: leme-obc --device PATH [--baud N] [--cycle SECONDS]\n");
}

int main(int argc, char** argv) {
    const char* device = NULL;
    long baud = 115200;
    double cycle = 1.0;
    for (int i = 1; i < argc; ++i) {
        const int has_value = i + 1 < argc;
        if (strcmp(argv[i], "--device") == 0 && has_value) {
            device = argv[++i];
        } else if (strcmp(argv[i], "--baud") == 0 && has_value) {
            char* end = NULL;
            baud = strtol(argv[++i], &end, 10);
            if (*end != '\0') baud = -1;
        } else if (strcmp(argv[i], "--cycle") == 0 && has_value) {
            char* end = NULL;
            cycle = strtod(argv[++i], &end);
            if (*end != '\0' || !(cycle > 0.0)) {
                fprintf(stderr,
                        "leme-obc: --cycle: expected a positive number of seconds, got "
                        "\"%s\"\n",
                        argv[i]);
                return 2;
            }
        } else {
            usage();
            return 2;
        }
    }
    speed_t speed;
    if (!device || !baud_constant(baud, &speed)) {
        if (device) fprintf(stderr, "leme-obc: --baud: unsupported rate %ld\n", baud);
        usage();
        return 2;
    }
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);

    const int fd = open_device(device, speed);
    if (fd < 0) return 1;
    fprintf(stderr, "leme-obc: %s at %ld bit/s, cycle %g s\n", device, baud, cycle);

    static obc_app app;
    obc_app_init(&app);
    double next = now_seconds() + cycle;
    double last_rx = now_seconds();
    while (!g_stop) {
        const double wait = next - now_seconds();
        struct pollfd p = {fd, POLLIN, 0};
        const int ready = poll(&p, 1, wait > 0 ? (int)(wait * 1000.0) + 1 : 0);
        if (ready > 0 && (p.revents & POLLIN)) {
            uint8_t bytes[256];
            const ssize_t n = read(fd, bytes, sizeof bytes);
            if (n > 0) {
                obc_app_receive(&app, bytes, (size_t)n);
                last_rx = now_seconds();
            }
        } else if (ready > 0 && (p.revents & (POLLHUP | POLLERR))) {
            /* the other end of a pseudo-terminal is closed: wait for it to come back */
            struct timespec pause = {0, 20000000};
            nanosleep(&pause, NULL);
        } else if (ready == 0 && now_seconds() - last_rx > 0.05) {
            /* 50 ms without a byte (a frame takes 6 ms at 115 200 bit/s): a partial frame will
             * not complete */
            obc_parser_idle(&app.parser);
        }
        const double now = now_seconds();
        if (now >= next) {
            uint8_t frame[OBC_FRAME_MAX];
            const size_t size = obc_app_cycle(&app, frame, sizeof frame);
            if (size > 0 && write_all(fd, frame, size) != 0) {
                fprintf(stderr, "leme-obc: write to %s failed: %s\n", device, strerror(errno));
            }
            next += cycle;
            if (next < now) next = now + cycle; /* fell behind (suspended): no burst of cycles */
        }
    }
    close(fd);
    fprintf(stderr, "leme-obc: stopped after %u cycles\n", (unsigned)app.cycles);
    return 0;
}
