#include "remote/protocol.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <algorithm>

#include "kernel/journal.h"
#include "kernel/literal.h"
#include "remote/json_values.h"

namespace leme::remote {

namespace {

std::optional<ClientMessageType> messageType(const QString& name) {
    if (name == QLatin1String("hello")) return ClientMessageType::Hello;
    if (name == QLatin1String("list")) return ClientMessageType::List;
    if (name == QLatin1String("subscribe")) return ClientMessageType::Subscribe;
    if (name == QLatin1String("steer")) return ClientMessageType::Steer;
    if (name == QLatin1String("control")) return ClientMessageType::Control;
    if (name == QLatin1String("ping")) return ClientMessageType::Ping;
    return std::nullopt;
}

// {action, path, value?}: the structured form of set, force, unforce and trigger.
bool parseStructuredSteer(const QJsonObject& o, SteeringCommand& command, QString& error) {
    const QString action = o.value(QLatin1String("action")).toString();
    const auto parsed = parseSteeringAction(action.toStdString());
    if (!parsed || (*parsed != SteeringAction::Set && *parsed != SteeringAction::Force &&
                    *parsed != SteeringAction::Unforce && *parsed != SteeringAction::Trigger)) {
        error = QStringLiteral(
                    "steer: \"action\" must be set, force, unforce or trigger (or "
                    "send \"command\" in the journal's words), got \"%1\"")
                    .arg(action);
        return false;
    }
    command = SteeringCommand{};
    command.action = *parsed;
    const QString path = o.value(QLatin1String("path")).toString();
    if (path.isEmpty()) {
        error = QStringLiteral("steer: \"path\" is missing");
        return false;
    }
    // The path is journaled as one word: a space, a '#' or a control character in it would
    // make the journal line read as another command, or none.
    if (std::any_of(path.begin(), path.end(), [](QChar c) {
            return c.unicode() <= 0x20 || c.unicode() == 0x7f || c == QLatin1Char('#');
        })) {
        error = QStringLiteral(
                    "steer: \"path\" is one word, without spaces, '#' or control "
                    "characters, got \"%1\"")
                    .arg(path);
        return false;
    }
    command.target = path.toStdString();
    if (command.needsValue()) {
        if (!o.contains(QLatin1String("value"))) {
            error = QStringLiteral("steer: %1 needs a \"value\"").arg(action);
            return false;
        }
        QString why;
        if (!literalFromJson(o.value(QLatin1String("value")), command.value, why)) {
            error = QStringLiteral("steer: \"value\": %1").arg(why);
            return false;
        }
    } else if (o.contains(QLatin1String("value"))) {
        error = QStringLiteral("steer: %1 takes no value").arg(action);
        return false;
    }
    return true;
}

}  // namespace

bool parseSteeringText(const QString& text, SteeringCommand& command, QString& error) {
    if (hasLineBreakingCharacter(text)) {
        error = QStringLiteral("steer: a command is one line, without control characters");
        return false;
    }
    // Read as a journal line is: a '#' outside a string starts a comment. Journaled whole, the
    // rest would otherwise come back as a comment on replay and the command as another one.
    std::string line = text.toStdString();
    if (const std::size_t hash = commentStart(line); hash != std::string::npos) line.erase(hash);
    line = QString::fromStdString(line).trimmed().toStdString();
    const std::size_t space = line.find_first_of(" \t");
    const std::string word = line.substr(0, space);
    const auto action = parseSteeringAction(word);
    if (!action) {
        error = QStringLiteral(
                    "steer: unknown command \"%1\" (expected set, force, unforce, "
                    "trigger, link, unlink, reschedule, reload or assign)")
                    .arg(QString::fromStdString(word));
        return false;
    }
    const std::string rest = space == std::string::npos ? std::string() : line.substr(space);
    std::size_t badOffset = 0;
    std::string why;
    if (!parseSteeringArguments(*action, rest, command, badOffset, why)) {
        error = QStringLiteral("steer: \"%1\" at column %2: %3")
                    .arg(text.trimmed())
                    .arg(word.size() + badOffset + 1)
                    .arg(QString::fromStdString(why));
        return false;
    }
    return true;
}

bool parseClientMessage(const QByteArray& text, ClientMessage& message, QString& error) {
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(text, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        error = QStringLiteral("not JSON: %1 at offset %2")
                    .arg(parseError.errorString())
                    .arg(parseError.offset);
        return false;
    }
    if (!document.isObject()) {
        error = QStringLiteral("a message must be a JSON object with a \"type\"");
        return false;
    }
    const QJsonObject o = document.object();
    message = ClientMessage{};
    message.id = o.value(QLatin1String("id"));  // set first: an error answers it too
    const QString typeName = o.value(QLatin1String("type")).toString();
    const auto type = messageType(typeName);
    if (!type) {
        error = QStringLiteral(
                    "unknown message type \"%1\" (expected hello, list, subscribe, "
                    "steer, control or ping)")
                    .arg(typeName);
        return false;
    }
    message.type = *type;
    switch (*type) {
        case ClientMessageType::Hello:
            message.protocol = o.value(QLatin1String("protocol")).toInt(0);
            if (message.protocol != kProtocolVersion) {
                error = QStringLiteral("hello: \"protocol\" must be %1").arg(kProtocolVersion);
                return false;
            }
            // Typed strictly: a display sending "readOnly": "true" must not be let steer.
            for (const char* key : {"token", "name"}) {
                const QJsonValue v = o.value(QLatin1String(key));
                if (!v.isUndefined() && !v.isString()) {
                    error = QStringLiteral("hello: \"%1\" must be a string").arg(key);
                    return false;
                }
            }
            if (const QJsonValue v = o.value(QLatin1String("readOnly"));
                !v.isUndefined() && !v.isBool()) {
                error = QStringLiteral("hello: \"readOnly\" must be true or false");
                return false;
            }
            message.token = o.value(QLatin1String("token")).toString();
            message.name = o.value(QLatin1String("name")).toString();
            message.readOnly = o.value(QLatin1String("readOnly")).toBool(false);
            return true;
        case ClientMessageType::Subscribe: {
            const QJsonValue fields = o.value(QLatin1String("fields"));
            if (!fields.isArray()) {
                error = QStringLiteral("subscribe: \"fields\" must be an array of paths or globs");
                return false;
            }
            for (const QJsonValue& f : fields.toArray()) {
                if (!f.isString()) {
                    error = QStringLiteral("subscribe: every entry of \"fields\" is a string");
                    return false;
                }
                message.fields << f.toString();
            }
            if (o.contains(QLatin1String("rate"))) {
                message.rate = o.value(QLatin1String("rate")).toDouble(-1.0);
                // Bounded below too: the period, 1/rate, must fit the clock's nanoseconds.
                if (!(message.rate >= kMinFrameRate && message.rate <= kMaxFrameRate)) {
                    error = QStringLiteral("subscribe: \"rate\" must be %1 to %2 frames a second")
                                .arg(kMinFrameRate)
                                .arg(kMaxFrameRate);
                    return false;
                }
            }
            return true;
        }
        case ClientMessageType::Steer:
            if (o.contains(QLatin1String("command"))) {
                return parseSteeringText(o.value(QLatin1String("command")).toString(),
                                         message.command, error);
            }
            return parseStructuredSteer(o, message.command, error);
        case ClientMessageType::Control: {
            const QString action = o.value(QLatin1String("action")).toString();
            if (action == QLatin1String("run")) {
                message.control = RunRequest::Run;
            } else if (action == QLatin1String("hold")) {
                message.control = RunRequest::Hold;
            } else if (action == QLatin1String("step")) {
                message.control = RunRequest::Step;
            } else {
                error = QStringLiteral("control: \"action\" must be run, hold or step, got \"%1\"")
                            .arg(action);
                return false;
            }
            return true;
        }
        case ClientMessageType::List:
        case ClientMessageType::Ping:
            return true;
    }
    return true;
}

QByteArray encode(const QJsonObject& message) {
    return QJsonDocument(message).toJson(QJsonDocument::Compact);
}

QJsonObject answerMessage(const QJsonValue& id, bool ok, const QString& error) {
    QJsonObject o{{QStringLiteral("type"), QStringLiteral("answer")},
                  {QStringLiteral("id"), id},
                  {QStringLiteral("ok"), ok}};
    if (!ok) o.insert(QStringLiteral("error"), error);
    return o;
}

QJsonObject errorMessage(const QString& error, quint64 malformed, const QJsonValue& id) {
    QJsonObject o{{QStringLiteral("type"), QStringLiteral("error")},
                  {QStringLiteral("error"), error},
                  {QStringLiteral("malformed"), static_cast<qint64>(malformed)}};
    if (!id.isUndefined() && !id.isNull()) o.insert(QStringLiteral("id"), id);
    return o;
}

}  // namespace leme::remote
