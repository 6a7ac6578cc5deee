#include "kernel/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace leme {

namespace {

std::string failure(const std::string& path, const std::string& what) {
    std::string message = path;
    message.append(": ").append(what).append(" (").append(std::strerror(errno)).append(")");
    return message;
}

// After a power cut the rename itself is only certain once the folder is synced.
void syncFolderOf(const std::string& path) {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

std::string temporaryPathFor(const std::string& path) { return path + ".tmp"; }

Result writeFileAtomically(const std::string& path, const std::vector<std::byte>& bytes,
                           bool durable) {
    const std::string temporary = temporaryPathFor(path);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) return Result::failure(failure(path, "cannot write"));
    std::size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n <= 0) {
            const std::string message = failure(path, "write failed");
            ::close(fd);
            ::unlink(temporary.c_str());
            return Result::failure(message);
        }
        written += static_cast<std::size_t>(n);
    }
    const bool synced = !durable || ::fsync(fd) == 0;
    // The reason is read from errno before close() can change it.
    const std::string syncFailure = synced ? std::string() : failure(path, "cannot sync it");
    ::close(fd);
    if (!synced || std::rename(temporary.c_str(), path.c_str()) != 0) {
        const std::string message =
            synced ? failure(path, "cannot put the file in place") : syncFailure;
        ::unlink(temporary.c_str());
        return Result::failure(message);
    }
    if (durable) syncFolderOf(path);
    return Result::success();
}

Result commitTemporary(const std::string& temporary, const std::string& path, bool durable) {
    if (durable) {
        const int fd = ::open(temporary.c_str(), O_RDONLY);
        const bool synced = fd >= 0 && ::fsync(fd) == 0;
        if (fd >= 0) ::close(fd);
        if (!synced) {
            const std::string message = failure(path, "cannot sync " + temporary);
            ::unlink(temporary.c_str());
            return Result::failure(message);
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const std::string message = failure(path, "cannot put the file in place");
        ::unlink(temporary.c_str());
        return Result::failure(message);
    }
    if (durable) syncFolderOf(path);
    return Result::success();
}

}  // namespace leme
