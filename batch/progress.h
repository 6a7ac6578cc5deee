#pragma once
// The batch's progress on stderr: runs done (of all), failed, the rate and the time left. On a
// terminal one line rewritten in place at most every half second; into a file or a pipe (a
// Slurm log) a line every ten seconds. Always a last line.

#include <chrono>
#include <cstddef>

namespace leme::batch {

class Progress {
  public:
    Progress(std::size_t total, std::size_t alreadyDone, bool quiet);
    void runDone(bool ok);
    void maybePrint();
    void finish();

  private:
    void print(bool last);
    std::size_t total_;
    std::size_t already_;
    std::size_t done_ = 0;
    std::size_t failed_ = 0;
    bool quiet_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point lastPrint_;
};

}  // namespace leme::batch
