#pragma once
// One connected client: who it is, what it may do, what it watches and what it cost.

#include <QPointer>
#include <QString>
#include <QWebSocket>
#include <chrono>
#include <cstdint>
#include <vector>

#include "remote/rate_limiter.h"

namespace leme::remote {

// What the workbench shows of a client, and the tests check.
struct ClientStatus {
    QString name;
    QString peer;  // address:port
    bool readOnly = false;
    std::uint64_t commands = 0;  // steering and control messages taken
    std::uint64_t malformed = 0;
    std::uint64_t rateLimited = 0;
    std::uint64_t framesSent = 0;
    std::uint64_t framesDropped = 0;  // skipped because the client had not read the last ones
};

// What a token lets a client do.
enum class Access { None, Watch, Steer };

struct ClientSession {
    ClientSession(QWebSocket* s, double rate, double burst) : socket(s), limiter(rate, burst) {}

    QPointer<QWebSocket> socket;
    bool authenticated = false;         // the token was right; until then only hello is taken
    Access queryAccess = Access::None;  // what ?token= gave: the hello then needs none
    ClientStatus status;
    std::vector<int> fields;  // subscribed field indices, in the order asked
    std::chrono::steady_clock::duration framePeriod = std::chrono::milliseconds(100);
    std::chrono::steady_clock::time_point nextFrame;
    RateLimiter limiter;
    std::chrono::steady_clock::time_point lastLimitError;
};

}  // namespace leme::remote
