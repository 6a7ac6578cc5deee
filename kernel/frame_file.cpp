#include "kernel/frame_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace leme {

namespace {
constexpr std::size_t kMaxQueuedChunks = 8;
}

FrameWriter::FrameWriter(std::string path, std::size_t frameSize, std::size_t framesPerChunk)
    : path_(std::move(path)), frameSize_(frameSize), framesPerChunk_(framesPerChunk) {
    current_.reserve(frameSize_ * framesPerChunk_);
}

FrameWriter::~FrameWriter() {
    if (fd_ >= 0) flush();
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
}

Result FrameWriter::open() {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd_ < 0) return Result::failure(path_ + ": cannot write (" + std::strerror(errno) + ")");
    thread_ = std::thread([this] { writerLoop(); });
    return Result::success();
}

void FrameWriter::add(const std::byte* frame) {
    current_.insert(current_.end(), frame, frame + frameSize_);
    if (current_.size() >= frameSize_ * framesPerChunk_) handOver();
}

void FrameWriter::handOver() {
    if (current_.empty()) return;
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < kMaxQueuedChunks; });
    queue_.push_back(std::move(current_));
    current_ = {};
    current_.reserve(frameSize_ * framesPerChunk_);
    lock.unlock();
    changed_.notify_all();
}

Result FrameWriter::flush() {
    handOver();
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.empty() && !busy_; });
    if (!error_.empty()) return Result::failure(error_);
    if (fd_ >= 0) ::fsync(fd_);
    return Result::success();
}

void FrameWriter::writerLoop() {
    while (true) {
        std::vector<std::byte> raw;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
            if (queue_.empty()) return;
            raw = std::move(queue_.front());
            queue_.pop_front();
            busy_ = true;
        }
        changed_.notify_all();
        // Compression happens here, off the simulation thread.
        const std::vector<std::byte> chunk = encodeChunk(raw, frameSize_);
        std::size_t written = 0;
        while (written < chunk.size()) {
            const ssize_t n = ::write(fd_, chunk.data() + written, chunk.size() - written);
            if (n <= 0) {
                std::lock_guard lock(mutex_);
                error_ = path_ + ": write failed (" + std::strerror(errno) + ")";
                break;
            }
            written += static_cast<std::size_t>(n);
        }
        {
            std::lock_guard lock(mutex_);
            busy_ = false;
        }
        changed_.notify_all();
    }
}

FrameReader::~FrameReader() {
    if (fd_ >= 0) ::close(fd_);
}

Result FrameReader::open(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDONLY);
    if (fd_ < 0) return Result::failure(path + ": cannot open (" + std::strerror(errno) + ")");
    struct stat info {};
    ::fstat(fd_, &info);
    const auto fileSize = static_cast<std::uint64_t>(info.st_size);
    std::uint64_t offset = 0;
    std::byte headerBytes[ChunkHeader::kSize];
    while (offset + ChunkHeader::kSize <= fileSize) {
        if (::pread(fd_, headerBytes, sizeof headerBytes, static_cast<off_t>(offset)) !=
            static_cast<ssize_t>(sizeof headerBytes)) {
            break;
        }
        auto header = readChunkHeader(headerBytes, sizeof headerBytes);
        if (!header || offset + ChunkHeader::kSize + header->compressedSize > fileSize) break;
        if (frameSize_ == 0) frameSize_ = header->frameSize;
        if (header->frameSize != frameSize_ ||
            (!index_.empty() && header->firstTime < index_.back().header.lastTime)) {
            return Result::failure(path + ": chunk at byte " + std::to_string(offset) +
                                   " does not follow the one before");
        }
        index_.push_back({offset, *header});
        offset += ChunkHeader::kSize + header->compressedSize;
    }
    droppedBytes_ = fileSize - offset;
    // The last complete chunk must also decode; a torn body with an intact header is dropped.
    while (!index_.empty() && chunk(index_.size() - 1).empty()) {
        droppedBytes_ += ChunkHeader::kSize + index_.back().header.compressedSize;
        index_.pop_back();
        cachedChunk_ = SIZE_MAX;
    }
    return Result::success();
}

std::uint64_t FrameReader::frameCount() const {
    std::uint64_t n = 0;
    for (const auto& e : index_) n += e.header.frameCount;
    return n;
}

const std::vector<std::byte>& FrameReader::chunk(std::size_t index) {
    if (index == cachedChunk_) return cache_;
    const Entry& e = index_[index];
    std::vector<std::byte> body(e.header.compressedSize);
    const auto n =
        ::pread(fd_, body.data(), body.size(), static_cast<off_t>(e.offset + ChunkHeader::kSize));
    cache_ = n == static_cast<ssize_t>(body.size()) ? decodeChunk(e.header, body.data())
                                                    : std::vector<std::byte>{};
    cachedChunk_ = index;
    return cache_;
}

std::optional<std::vector<std::byte>> FrameReader::frameAt(Nanoseconds t) {
    if (index_.empty() || t < firstTime()) return std::nullopt;
    // The last chunk starting at or before t holds the answer.
    auto it = std::upper_bound(
        index_.begin(), index_.end(), t,
        [](Nanoseconds time, const Entry& e) { return time < e.header.firstTime; });
    const std::size_t c = static_cast<std::size_t>(it - index_.begin()) - 1;
    const std::vector<std::byte>& frames = chunk(c);
    if (frames.empty()) return std::nullopt;
    std::size_t best = 0;
    for (std::size_t f = 0; f < index_[c].header.frameCount; ++f) {
        Nanoseconds ft;
        std::memcpy(&ft, frames.data() + f * frameSize_, sizeof ft);
        if (ft > t) break;
        best = f;
    }
    return std::vector<std::byte>(
        frames.begin() + static_cast<std::ptrdiff_t>(best * frameSize_),
        frames.begin() + static_cast<std::ptrdiff_t>((best + 1) * frameSize_));
}

}  // namespace leme
