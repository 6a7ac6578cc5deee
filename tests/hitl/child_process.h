#pragma once
// A program the test starts and stops by its own process id (leme-obc, leme-cli, QEMU), its
// standard output and error going to a file the test can read.

#include <sys/types.h>

#include <string>
#include <vector>

namespace leme::testing {

class ChildProcess {
  public:
    ChildProcess(std::vector<std::string> argv, std::string outputFile);
    ~ChildProcess();  // kills it if it still runs
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    pid_t pid() const { return pid_; }
    void kill();  // SIGKILL and reap
    int wait();   // exit status, or -1 when killed by a signal
    std::string output() const;

  private:
    pid_t pid_ = -1;
    std::string outputFile_;
};

}  // namespace leme::testing
