#include "batch/progress.h"

#include <unistd.h>

#include <cstdio>

namespace leme::batch {

Progress::Progress(std::size_t total, std::size_t alreadyDone, bool quiet)
    : total_(total),
      already_(alreadyDone),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      lastPrint_(start_) {}

void Progress::runDone(bool ok) {
    ++done_;
    if (!ok) ++failed_;
}

void Progress::maybePrint() {
    const auto now = std::chrono::steady_clock::now();
    const auto every = terminal_ ? std::chrono::milliseconds(500) : std::chrono::seconds(10);
    if (now - lastPrint_ >= every) print(false);
}

void Progress::finish() { print(true); }

void Progress::print(bool last) {
    lastPrint_ = std::chrono::steady_clock::now();
    if (quiet_ && !last) return;
    const double elapsed = std::chrono::duration<double>(lastPrint_ - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
    const std::size_t left = total_ - already_ - done_;
    char eta[32] = "?";
    if (rate > 0) {
        const long seconds = static_cast<long>(static_cast<double>(left) / rate + 0.5);
        std::snprintf(eta, sizeof eta, "%ld:%02ld:%02ld", seconds / 3600, seconds / 60 % 60,
                      seconds % 60);
    }
    std::fprintf(stderr, "%sleme-batch: %zu/%zu done, %zu failed, %.2f runs/s, %s left%s",
                 terminal_ ? "\r" : "", already_ + done_, total_, failed_, rate, eta,
                 terminal_ && !last ? "   " : "\n");
    std::fflush(stderr);
}

}  // namespace leme::batch
