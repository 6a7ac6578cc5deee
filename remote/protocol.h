#pragma once
// The remote steering protocol, version 1 (docs/remote.md has every message with examples).
// One JSON object per WebSocket text message, with a "type".
// Client to server:
//   hello      {protocol, token?, name?, readOnly?}  first; the token unless given as ?token=
//   list       {id?}                                 the fields with their metadata
//   subscribe  {id?, fields: [GLOB...], rate?}       replaces the client's subscription
//   steer      {id?, command: "set PATH VALUE"} or {id?, action, path, value?}
//   control    {id?, action: "run" | "hold" | "step"}
//   ping       {id?}
// Server to client: welcome, fields, answer {id, ok, error?}, frame, log, error, pong.

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>
#include <optional>

#include "kernel/simulator.h"
#include "kernel/steering_command.h"

namespace leme::remote {

inline constexpr int kProtocolVersion = 1;
inline constexpr double kMinFrameRate = 0.01;  // frames a second a subscription may ask
inline constexpr double kMaxFrameRate = 60.0;

enum class ClientMessageType { Hello, List, Subscribe, Steer, Control, Ping };

struct ClientMessage {
    ClientMessageType type = ClientMessageType::Ping;
    QJsonValue id;  // echoed in the answer, whatever the client chose (number or string)
    // hello
    int protocol = 0;
    QString token;
    QString name;
    bool readOnly = false;  // a client may ask to watch only
    // subscribe
    QStringList fields;
    double rate = 10.0;  // frames a second
    // steer
    SteeringCommand command;
    // control
    RunRequest control = RunRequest::Hold;
};

// False with a message that says what is wrong, for the error answer; `message.id` is then
// still the object's "id", so the error carries it.
bool parseClientMessage(const QByteArray& text, ClientMessage& message, QString& error);

// A steering command in the journal's words ("force STR.STR_Y_Valid false").
bool parseSteeringText(const QString& text, SteeringCommand& command, QString& error);

QByteArray encode(const QJsonObject& message);
QJsonObject answerMessage(const QJsonValue& id, bool ok, const QString& error = {});
QJsonObject errorMessage(const QString& error, quint64 malformed, const QJsonValue& id = {});

}  // namespace leme::remote
