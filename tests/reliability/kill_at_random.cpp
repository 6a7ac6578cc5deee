#include "tests/reliability/kill_at_random.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>

namespace leme::testing {

namespace {
[[noreturn]] void execQuietly(const std::vector<std::string>& argv) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    std::_Exit(127);
}
}  // namespace

bool KillAtRandom::killForked(std::chrono::microseconds maxDelay,
                              const std::function<void(const std::function<void()>& ready)>& work,
                              std::string& error) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        error = "pipe failed";
        return false;
    }
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        work([&] {
            const char byte = 1;
            (void)!::write(fds[1], &byte, 1);
        });
        std::_Exit(0);  // no atexit handlers or static destructors of the parent's test
    }
    ::close(fds[1]);
    return wait(pid, fds[0], maxDelay, error);
}

bool KillAtRandom::killProgram(std::chrono::microseconds maxDelay,
                               const std::vector<std::string>& argv, std::string& error) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        error = "pipe failed";
        return false;
    }
    const pid_t pid = ::fork();
    if (pid == 0) execQuietly(argv);  // the pipe closes at the exec, which starts the clock
    ::close(fds[1]);
    return wait(pid, fds[0], maxDelay, error);
}

bool KillAtRandom::wait(int pid, int readyFd, std::chrono::microseconds maxDelay,
                        std::string& error) {
    char byte;
    (void)!::read(readyFd, &byte, 1);  // a byte from ready(), or end of file at exec or exit
    ::close(readyFd);
    std::uniform_int_distribution<std::int64_t> delay(0, maxDelay.count());
    std::this_thread::sleep_for(std::chrono::microseconds(delay(random_)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) {
        ++killed_;
        return true;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        ++finished_;
        return true;
    }
    error = "the writer failed by itself (status " + std::to_string(status) + ")";
    return false;
}

std::string checkInChild(const std::function<std::string()>& check) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return "pipe failed";
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        const std::string message = check();
        (void)!::write(fds[1], message.data(), message.size());
        std::_Exit(0);
    }
    ::close(fds[1]);
    std::string message;
    char buffer[512];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) {
        message.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        return "the reader crashed (status " + std::to_string(status) + ")";
    }
    return message;
}

bool timeForked(const std::function<void()>& round, std::chrono::microseconds& took) {
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        round();
        std::_Exit(0);
    }
    int status = 0;
    if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return false;
    took = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() -
                                                                 start);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

bool runProgram(const std::vector<std::string>& argv, std::chrono::microseconds& took) {
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        execQuietly(argv);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    took = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() -
                                                                 start);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

bool timeProgram(const std::vector<std::string>& argv, std::chrono::microseconds& took) {
    took = std::chrono::microseconds(500'000);
    for (int run = 0; run < 3; ++run) {
        std::chrono::microseconds once;
        if (!runProgram(argv, once)) return false;
        took = std::min(took, once);
    }
    return true;
}

bool readFile(const std::string& path, std::string& bytes) {
    std::ifstream in(path, std::ios::binary);
    bytes.clear();
    if (!in) return false;
    std::stringstream s;
    s << in.rdbuf();
    bytes = s.str();
    return true;
}

}  // namespace leme::testing
