#pragma once
// One open serial device. Real ports go through libserialport (port, baud, parity, flow
// control). libserialport 0.1.1 refuses terminals without modem control lines (its sp_open asks
// for them with TIOCMGET), which is what a pseudo-terminal is; those are opened with termios
// directly, so the tests and QEMU's -serial pty work with the same code path above this class.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

struct sp_port;

namespace leme::models {

enum class SerialParity { None = 0, Odd = 1, Even = 2 };
enum class SerialFlow { None = 0, RtsCts = 1, XonXoff = 2 };

struct SerialSettings {
    std::string device;
    int baud = 115200;
    SerialParity parity = SerialParity::None;
    SerialFlow flow = SerialFlow::None;
};

class SerialPort {
  public:
    SerialPort() = default;
    ~SerialPort() { close(); }
    SerialPort(const SerialPort&) = delete;
    SerialPort& operator=(const SerialPort&) = delete;

    // Opens and configures 8 data bits, 1 stop bit; on failure returns false and sets `error`.
    bool open(const SerialSettings& settings, std::string& error);
    void close();
    bool isOpen() const { return port_ != nullptr || fd_ >= 0; }
    // Waits up to timeoutMs for bytes; returns how many were read, 0 on timeout, -1 when the
    // device is gone (unplugged, the other end of a pseudo-terminal closed for good).
    long read(std::uint8_t* data, std::size_t size, int timeoutMs);
    // Writes everything within timeoutMs; false on error or timeout.
    bool write(const std::uint8_t* data, std::size_t size, int timeoutMs);

    // The serial ports libserialport finds ("/dev/ttyACM0  TI Stellaris ..."), names only.
    static std::vector<std::string> listPorts();

  private:
    bool openTermios(const SerialSettings& settings, std::string& error);
    sp_port* port_ = nullptr;
    int fd_ = -1;  // the termios fallback
};

}  // namespace leme::models
