#include "models/hitl/serial_port.h"

#include <fcntl.h>
#include <libserialport.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace leme::models {

namespace {

std::string lastSpError() {
    char* message = sp_last_error_message();
    std::string text = message ? message : "unknown error";
    sp_free_error_message(message);
    return text;
}

bool baudConstant(int baud, speed_t& out) {
    struct Rate {
        int baud;
        speed_t constant;
    };
    constexpr Rate kRates[] = {{9600, B9600},     {19200, B19200},   {38400, B38400},
                               {57600, B57600},   {115200, B115200}, {230400, B230400},
                               {460800, B460800}, {921600, B921600}};
    for (const Rate& r : kRates) {
        if (r.baud == baud) {
            out = r.constant;
            return true;
        }
    }
    return false;
}

// A terminal whose driver has no modem lines: what libserialport cannot open.
bool isTerminalWithoutModemLines(const std::string& device) {
    const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) return false;
    termios tio{};
    int bits = 0;
    const bool terminal = tcgetattr(fd, &tio) == 0;
    const bool noModem = terminal && ioctl(fd, TIOCMGET, &bits) != 0;
    ::close(fd);
    return noModem;
}

}  // namespace

bool SerialPort::open(const SerialSettings& s, std::string& error) {
    close();
    if (s.device.empty()) {
        error = "no device given";
        return false;
    }
    if (::access(s.device.c_str(), F_OK) != 0) {
        error = "cannot open " + s.device + ": " + std::strerror(errno);
        return false;
    }
    if (isTerminalWithoutModemLines(s.device)) return openTermios(s, error);

    if (sp_get_port_by_name(s.device.c_str(), &port_) != SP_OK) {
        error = "cannot find " + s.device + ": " + lastSpError();
        port_ = nullptr;
        return false;
    }
    auto fail = [&](const std::string& what) {
        error = what + " " + s.device + ": " + lastSpError();
        close();
        return false;
    };
    if (sp_open(port_, SP_MODE_READ_WRITE) != SP_OK) {
        sp_free_port(port_);
        port_ = nullptr;
        error = "cannot open " + s.device + ": " + lastSpError();
        return false;
    }
    const sp_parity parity = s.parity == SerialParity::Odd    ? SP_PARITY_ODD
                             : s.parity == SerialParity::Even ? SP_PARITY_EVEN
                                                              : SP_PARITY_NONE;
    const sp_flowcontrol flow = s.flow == SerialFlow::RtsCts    ? SP_FLOWCONTROL_RTSCTS
                                : s.flow == SerialFlow::XonXoff ? SP_FLOWCONTROL_XONXOFF
                                                                : SP_FLOWCONTROL_NONE;
    if (sp_set_baudrate(port_, s.baud) != SP_OK) return fail("cannot set the baud rate of");
    if (sp_set_bits(port_, 8) != SP_OK || sp_set_stopbits(port_, 1) != SP_OK)
        return fail("cannot set 8 data bits, 1 stop bit on");
    if (sp_set_parity(port_, parity) != SP_OK) return fail("cannot set the parity of");
    if (sp_set_flowcontrol(port_, flow) != SP_OK) return fail("cannot set the flow control of");
    return true;
}

bool SerialPort::openTermios(const SerialSettings& s, std::string& error) {
    speed_t speed{};
    if (!baudConstant(s.baud, speed)) {
        error = s.device + ": unsupported baud rate " + std::to_string(s.baud);
        return false;
    }
    fd_ = ::open(s.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) {
        error = "cannot open " + s.device + ": " + std::strerror(errno);
        return false;
    }
    termios tio{};
    tcgetattr(fd_, &tio);
    cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | PARODD | CRTSCTS);
    if (s.parity != SerialParity::None) tio.c_cflag |= PARENB;
    if (s.parity == SerialParity::Odd) tio.c_cflag |= PARODD;
    if (s.flow == SerialFlow::RtsCts) tio.c_cflag |= CRTSCTS;
    if (s.flow == SerialFlow::XonXoff) tio.c_iflag |= IXON | IXOFF;
    cfsetispeed(&tio, speed);
    cfsetospeed(&tio, speed);
    if (tcsetattr(fd_, TCSANOW, &tio) != 0) {
        error = "cannot configure " + s.device + ": " + std::strerror(errno);
        close();
        return false;
    }
    return true;
}

void SerialPort::close() {
    if (port_) {
        sp_close(port_);
        sp_free_port(port_);
        port_ = nullptr;
    }
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
}

long SerialPort::read(std::uint8_t* data, std::size_t size, int timeoutMs) {
    if (port_) {
        // sp_blocking_read_next returns as soon as some bytes are there.
        const sp_return n =
            sp_blocking_read_next(port_, data, size, static_cast<unsigned>(timeoutMs));
        return n < 0 ? -1 : static_cast<long>(n);
    }
    if (fd_ < 0) return -1;
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, timeoutMs);
    if (ready <= 0) return ready < 0 && errno != EINTR ? -1 : 0;
    if ((p.revents & POLLIN) == 0) {
        // POLLHUP on a pseudo-terminal: nobody holds the other end (the OBC program is not
        // running). Report it as gone so the link reopens and waits.
        return -1;
    }
    const ssize_t n = ::read(fd_, data, size);
    if (n < 0) return errno == EAGAIN || errno == EINTR ? 0 : -1;
    return static_cast<long>(n);
}

bool SerialPort::write(const std::uint8_t* data, std::size_t size, int timeoutMs) {
    if (port_) {
        const sp_return n = sp_blocking_write(port_, data, size, static_cast<unsigned>(timeoutMs));
        return n == static_cast<sp_return>(size);
    }
    if (fd_ < 0) return false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (size > 0) {
        const ssize_t n = ::write(fd_, data, size);
        if (n > 0) {
            data += n;
            size -= static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno != EAGAIN && errno != EINTR) return false;
        if (std::chrono::steady_clock::now() > deadline) return false;
        pollfd p{fd_, POLLOUT, 0};
        ::poll(&p, 1, 10);
    }
    return true;
}

std::vector<std::string> SerialPort::listPorts() {
    std::vector<std::string> names;
    sp_port** ports = nullptr;
    if (sp_list_ports(&ports) != SP_OK) return names;
    for (int i = 0; ports[i]; ++i) names.emplace_back(sp_get_port_name(ports[i]));
    sp_free_port_list(ports);
    return names;
}

}  // namespace leme::models
