#include "tests/hitl/pty_pair.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace leme::testing {

namespace {

int openMaster(std::string& slavePath, int& hold) {
    const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
        throw std::runtime_error("cannot create a pseudo-terminal");
    }
    slavePath = ptsname(master);
    // Holding the slave open keeps the master readable while the programs under test come and
    // go (a master whose slave is closed only says POLLHUP); raw so no byte is translated.
    hold = ::open(slavePath.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    termios tio{};
    tcgetattr(hold, &tio);
    cfmakeraw(&tio);
    tcsetattr(hold, TCSANOW, &tio);
    return master;
}

void writeSome(int fd, const std::uint8_t* data, std::size_t size) {
    // Non-blocking: with nobody reading the other end, excess bytes are dropped as on a line.
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n <= 0) return;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

}  // namespace

PtyPair::PtyPair() {
    masterA_ = openMaster(pathA_, holdA_);
    masterB_ = openMaster(pathB_, holdB_);
    thread_ = std::thread([this] { relay(); });
}

PtyPair::~PtyPair() {
    stop_ = true;
    thread_.join();
    for (int fd : {masterA_, masterB_, holdA_, holdB_}) ::close(fd);
}

void PtyPair::injectToA(const std::vector<std::uint8_t>& bytes) {
    std::lock_guard lock(injectMutex_);
    inject_.insert(inject_.end(), bytes.begin(), bytes.end());
}

void PtyPair::relay() {
    using Clock = std::chrono::steady_clock;
    std::uint8_t buffer[4096];
    // When each direction's line is free again: bytes leave one after another at the bit rate.
    Clock::time_point lineFree[2] = {Clock::now(), Clock::now()};
    auto pace = [&](int direction, std::size_t bytes) {
        const int rate = bitRate_;
        if (rate <= 0) return;
        const auto now = Clock::now();
        if (lineFree[direction] < now) lineFree[direction] = now;
        lineFree[direction] += std::chrono::nanoseconds(
            static_cast<long long>(1e9 * 10.0 * static_cast<double>(bytes) / rate));
        std::this_thread::sleep_until(lineFree[direction]);
    };
    while (!stop_) {
        pollfd p[2] = {{masterA_, POLLIN, 0}, {masterB_, POLLIN, 0}};
        ::poll(p, 2, 5);
        {
            std::lock_guard lock(injectMutex_);
            if (!inject_.empty()) {
                writeSome(masterA_, inject_.data(), inject_.size());
                inject_.clear();
            }
        }
        if (p[0].revents & POLLIN) {
            const ssize_t n = ::read(masterA_, buffer, sizeof buffer);
            if (n > 0) {
                fromA_ += static_cast<std::size_t>(n);
                pace(0, static_cast<std::size_t>(n));
                writeSome(masterB_, buffer, static_cast<std::size_t>(n));
            }
        }
        if (p[1].revents & POLLIN) {
            const ssize_t n = ::read(masterB_, buffer, sizeof buffer);
            if (n > 0 && !silent_) {
                pace(1, static_cast<std::size_t>(n));
                writeSome(masterA_, buffer, static_cast<std::size_t>(n));
            }
        }
    }
}

}  // namespace leme::testing
