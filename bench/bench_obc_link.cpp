// Round trip of one sensor/command exchange with the OBC over a pseudo-terminal pair paced as a
// 115 200 bit/s line: the simulator side writes a sensor frame, the OBC side (obc_app, the code
// of leme-obc and the firmware) runs one cycle as soon as the frame is complete and answers; the
// time is until the command frame is parsed back. The line alone takes (68 + 48) bytes x 10 bits
// / 115 200 = 10.07 ms; the rest is the pseudo-terminals, the threads and the flight core.
#include <benchmark/benchmark.h>

#include <atomic>
#include <thread>

#include "models/hitl/serial_port.h"
#include "models/obc/computer/obc_app.h"
#include "models/obc/link/obc_frame.h"
#include "models/obc/link/obc_parser.h"
#include "tests/hitl/pty_pair.h"

namespace {

using leme::models::SerialPort;

void BM_RoundTrip(benchmark::State& state) {
    leme::testing::PtyPair pty;
    pty.setBitRate(static_cast<int>(state.range(0)));
    SerialPort sim;
    SerialPort board;
    std::string error;
    if (!sim.open({pty.pathA()}, error) || !board.open({pty.pathB()}, error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    // The OBC: answers each complete sensor frame at once (its cycle is not what is measured).
    std::atomic<bool> stop{false};
    std::thread obc([&] {
        static obc_app app;
        obc_app_init(&app);
        std::uint8_t buffer[256];
        while (!stop) {
            const long n = board.read(buffer, sizeof buffer, 5);
            if (n <= 0) continue;
            obc_app_receive(&app, buffer, static_cast<std::size_t>(n));
            std::uint8_t reply[OBC_FRAME_MAX];
            const std::size_t size = obc_app_cycle(&app, reply, sizeof reply);
            if (size > 0) board.write(reply, size, 100);
        }
    });

    obc_frame sensors{};
    sensors.type = OBC_FRAME_SENSORS;
    sensors.count = OBC_SENS_COUNT;
    sensors.values[OBC_SENS_MODE] = 1;
    sensors.values[OBC_SENS_RATE_VALID] = 1;
    for (int i = 0; i < 8; ++i) sensors.values[OBC_SENS_CSS_0 + i] = 0.1f * static_cast<float>(i);
    obc_parser parser;
    obc_parser_init(&parser);
    for (auto _ : state) {
        std::uint8_t bytes[OBC_FRAME_MAX];
        const std::size_t size = obc_frame_encode(&sensors, bytes, sizeof bytes);
        ++sensors.sequence;
        sim.write(bytes, size, 100);
        obc_frame reply{};
        bool got = false;
        while (!got) {
            std::uint8_t in[256];
            const long n = sim.read(in, sizeof in, 100);
            if (n < 0) break;
            obc_parser_feed(&parser, in, static_cast<std::size_t>(n));
            got = obc_parser_next(&parser, &reply) != 0;
        }
        if (!got) {
            state.SkipWithError("no answer");
            break;
        }
    }
    stop = true;
    obc.join();
    state.counters["bad_frames"] = obc_parser_bad_frames(&parser.stats);
}
BENCHMARK(BM_RoundTrip)->Arg(115200)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
