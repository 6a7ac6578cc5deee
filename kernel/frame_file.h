#pragma once
// Appending frames to a chunked frame file on a writer thread, and reading them back with an
// index of chunks for fast seeks. A torn chunk at the end (the process was killed mid-write) is
// detected by its header and CRC, and the file is read up to the last complete chunk.

#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "kernel/frame_codec.h"
#include "kernel/result.h"

namespace leme {

class FrameWriter {
  public:
    // frameSize includes the leading int64 time.
    FrameWriter(std::string path, std::size_t frameSize, std::size_t framesPerChunk = 100);
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    Result open();
    // Copies one frame. Blocks only when the writer thread is many chunks behind (back-pressure,
    // so a long AFAP run never loses frames or grows without bound).
    void add(const std::byte* frame);
    // Writes what is buffered and waits for the thread to finish writing it.
    Result flush();

  private:
    void writerLoop();
    void handOver();

    std::string path_;
    std::size_t frameSize_;
    std::size_t framesPerChunk_;
    std::vector<std::byte> current_;
    int fd_ = -1;
    std::thread thread_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::vector<std::byte>> queue_;
    bool busy_ = false;
    bool stopping_ = false;
    std::string error_;
};

class FrameReader {
  public:
    ~FrameReader();
    Result open(const std::string& path);
    std::size_t frameSize() const { return frameSize_; }
    bool empty() const { return index_.empty(); }
    Nanoseconds firstTime() const { return index_.front().header.firstTime; }
    Nanoseconds lastTime() const { return index_.back().header.lastTime; }
    std::uint64_t frameCount() const;
    std::uint64_t droppedBytes() const { return droppedBytes_; }

    // The latest frame at or before t; nullopt before the first frame.
    std::optional<std::vector<std::byte>> frameAt(Nanoseconds t);
    // Every frame with from <= time <= to, in time order.
    template <typename Callback>
    void forEach(Nanoseconds from, Nanoseconds to, Callback callback) {
        for (std::size_t c = 0; c < index_.size(); ++c) {
            if (index_[c].header.lastTime < from || index_[c].header.firstTime > to) continue;
            const std::vector<std::byte>& frames = chunk(c);
            if (frames.empty()) continue;  // a damaged chunk: its CRC or zlib stream failed
            for (std::size_t f = 0; f < index_[c].header.frameCount; ++f) {
                const std::byte* frame = frames.data() + f * frameSize_;
                Nanoseconds t;
                std::memcpy(&t, frame, sizeof t);
                if (t >= from && t <= to) callback(frame);
            }
        }
    }

  private:
    struct Entry {
        std::uint64_t offset;
        ChunkHeader header;
    };
    const std::vector<std::byte>& chunk(std::size_t index);

    int fd_ = -1;
    std::size_t frameSize_ = 0;
    std::vector<Entry> index_;
    std::uint64_t droppedBytes_ = 0;
    std::size_t cachedChunk_ = SIZE_MAX;
    std::vector<std::byte> cache_;
};

}  // namespace leme
