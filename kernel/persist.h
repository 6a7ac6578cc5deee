#pragma once
// Model-private state for snapshots (SMP2's IPersist): what a model keeps outside its published
// state fields (the time it last ran, an integrator's history, a random generator) it writes to a
// StateWriter in store() and reads back, in the same order, in restore().

#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace leme {

class StateWriter {
  public:
    template <typename T>
    requires std::is_trivially_copyable_v<T>
    void write(const T& value) {
        const auto* p = reinterpret_cast<const std::byte*>(&value);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }
    void writeString(const std::string& text) {
        write<std::uint64_t>(text.size());
        const auto* p = reinterpret_cast<const std::byte*>(text.data());
        bytes_.insert(bytes_.end(), p, p + text.size());
    }
    // Any standard random engine, through its text form (exact and portable).
    template <typename Engine>
    void writeEngine(const Engine& engine) {
        std::ostringstream s;
        s << engine;
        writeString(s.str());
    }
    const std::vector<std::byte>& bytes() const { return bytes_; }

  private:
    std::vector<std::byte> bytes_;
};

class StateReader {
  public:
    StateReader(const std::byte* data, std::size_t size) : data_(data), size_(size) {}

    template <typename T>
    requires std::is_trivially_copyable_v<T> T read() {
        need(sizeof(T));
        T value;
        std::memcpy(&value, data_ + position_, sizeof(T));
        position_ += sizeof(T);
        return value;
    }
    template <typename T>
    void read(T& value) {
        value = read<T>();
    }
    std::string readString() {
        const auto size = read<std::uint64_t>();
        need(size);
        std::string text(reinterpret_cast<const char*>(data_ + position_), size);
        position_ += size;
        return text;
    }
    template <typename Engine>
    void readEngine(Engine& engine) {
        std::istringstream s(readString());
        s >> engine;
        if (!s) throw std::runtime_error("snapshot: bad random generator state");
    }
    bool atEnd() const { return position_ == size_; }

  private:
    void need(std::size_t n) const {
        if (n > size_ - position_) throw std::runtime_error("snapshot: model state is truncated");
    }
    const std::byte* data_;
    std::size_t size_;
    std::size_t position_ = 0;
};

}  // namespace leme
