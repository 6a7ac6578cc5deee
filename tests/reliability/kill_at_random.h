#pragma once
// The power-cut tests' writer processes: a child forked (or a program started) that writes a
// file over and over, killed with SIGKILL a random delay after it says it has started, so the
// kill lands anywhere in a write. The delays come from a seeded generator: a failure reproduces.
// Checks that must not see the parent's caches (QSettings keeps one per process) run in a
// forked child of their own.

#include <chrono>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace leme::testing {

class KillAtRandom {
  public:
    explicit KillAtRandom(std::uint32_t seed) : random_(seed) {}

    // Forks; the child calls `work(ready)` and exits. The kill comes at most `maxDelay` after
    // the child calls ready(). False (and `error` set) if the child failed on its own.
    bool killForked(std::chrono::microseconds maxDelay,
                    const std::function<void(const std::function<void()>& ready)>& work,
                    std::string& error);
    // The same for a program (its output to /dev/null); the delay counts from the exec.
    bool killProgram(std::chrono::microseconds maxDelay, const std::vector<std::string>& argv,
                     std::string& error);

    int killed() const { return killed_; }      // killed while working
    int finished() const { return finished_; }  // done before the kill came

  private:
    bool wait(int pid, int readyFd, std::chrono::microseconds maxDelay, std::string& error);
    std::mt19937 random_;
    int killed_ = 0;
    int finished_ = 0;
};

// Runs `check` in a forked child and returns what it returns ("" when all is well), so it reads
// the files as a process that has just started would.
std::string checkInChild(const std::function<std::string()>& check);

// How long `round` takes in a forked child, from the fork to its exit: what a killed child's
// first round costs, copy-on-write of the parent's pages included (under ThreadSanitizer about
// twice the same round in the parent). False if the child failed.
bool timeForked(const std::function<void()>& round, std::chrono::microseconds& took);

// Runs a program to its end (its output to /dev/null); false if it failed. `took`: how long.
bool runProgram(const std::vector<std::string>& argv, std::chrono::microseconds& took);
// Runs it three times and gives the shortest, capped at 0.5 s: a sync that a busy disk stalls
// only makes a run longer, and the kills after must land inside the runs.
bool timeProgram(const std::vector<std::string>& argv, std::chrono::microseconds& took);

// The whole file as bytes ("" and false when it does not exist).
bool readFile(const std::string& path, std::string& bytes);

}  // namespace leme::testing
