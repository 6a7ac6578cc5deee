#pragma once
// A null-modem cable made of two pseudo-terminals, for the link tests: whatever is written on
// one slave (A) comes out of the other (B) and back, relayed by a thread through the masters.
// The test can cut the B -> A direction (a silent peer) and inject bytes towards A (garbage,
// truncated frames). Either end may close and reopen its slave; the relay waits for it.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace leme::testing {

class PtyPair {
  public:
    PtyPair();
    ~PtyPair();
    PtyPair(const PtyPair&) = delete;
    PtyPair& operator=(const PtyPair&) = delete;

    const std::string& pathA() const { return pathA_; }  // the simulator's side
    const std::string& pathB() const { return pathB_; }  // the OBC's side
    void setSilent(bool silent) { silent_ = silent; }    // drop what B sends
    // Paces each direction like a UART line at this rate (10 bits a byte: start, 8 data, stop);
    // 0, the default, relays as fast as the pseudo-terminals go.
    void setBitRate(int bitsPerSecond) { bitRate_ = bitsPerSecond; }
    void injectToA(const std::vector<std::uint8_t>& bytes);
    // Bytes that went A -> B so far (what the simulator sent).
    std::size_t bytesFromA() const { return fromA_.load(); }

  private:
    void relay();
    int masterA_ = -1;
    int masterB_ = -1;
    int holdA_ = -1;  // slaves held open so a master never sees a hang-up between users
    int holdB_ = -1;
    std::string pathA_;
    std::string pathB_;
    std::atomic<bool> silent_{false};
    std::atomic<int> bitRate_{0};
    std::atomic<bool> stop_{false};
    std::atomic<std::size_t> fromA_{0};
    std::mutex injectMutex_;
    std::vector<std::uint8_t> inject_;
    std::thread thread_;
};

}  // namespace leme::testing
