#pragma once
// A token bucket per client: `rate` messages a second on average, bursts up to `burst`. A
// message over the limit is answered with an error and dropped, so one client flooding the
// server costs it only the reading.

#include <chrono>

namespace leme::remote {

class RateLimiter {
  public:
    RateLimiter(double rate, double burst);
    // True when a message may go through now (and takes its token).
    bool take(std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now());

  private:
    double rate_;
    double burst_;
    double tokens_;
    std::chrono::steady_clock::time_point last_;
};

}  // namespace leme::remote
