#pragma once
// How long a thread, ready to run, waited for a CPU that its process was not using: the
// machine's time, not the program's (a hypervisor pausing a vCPU, another program). Used by the
// GUI stall measurements (tests/gui/gui_test_support.h, bench/soak) to tell a stall of the
// workbench from one of the machine. Linux only: elsewhere nothing is known, and nothing is
// left out.

#include <QThread>
#include <algorithm>
#include <cstdio>
#include <ctime>

namespace leme {

class MachineWaits {
  public:
    // Construct on the thread to watch (the GUI thread).
    MachineWaits()
        : cpus_(std::max(1, QThread::idealThreadCount())),
          wait_(runnableWaitMs()),
          cpu_(processCpuMs()) {}

    bool known() const { return wait_ >= 0.0; }

    // The machine's wait since the previous call (or the construction), `elapsedMs` of wall time
    // ago: the time this thread waited runnable, as far as the CPU time this process did not use
    // (cpus x elapsed - the process's CPU time) covers it. A CPU the process's own threads took
    // is the program's.
    double since(double elapsedMs) {
        const double wait = runnableWaitMs();
        const double cpu = processCpuMs();
        const double unused = std::max(0.0, cpus_ * elapsedMs - (cpu - cpu_));
        const double machine = known() && wait >= 0.0 ? std::min(wait - wait_, unused) : 0.0;
        wait_ = wait;
        cpu_ = cpu;
        return std::max(0.0, machine);
    }

    // The time the calling thread has waited, runnable, for a CPU (schedstat), in ms; negative
    // if the system does not say.
    static double runnableWaitMs() {
        std::FILE* file = std::fopen("/proc/thread-self/schedstat", "r");
        if (!file) return -1.0;
        long long runNs = 0;
        long long waitNs = 0;
        const bool read = std::fscanf(file, "%lld %lld", &runNs, &waitNs) == 2;
        std::fclose(file);
        return read ? static_cast<double>(waitNs) / 1e6 : -1.0;
    }

    static double processCpuMs() {
        timespec now{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
        return double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
    }

  private:
    double cpus_;
    double wait_;
    double cpu_;
};

}  // namespace leme
