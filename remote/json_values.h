#pragma once
// Field values and metadata as JSON. A value is a JSON number, a boolean, a string (an
// enumeration's name, a string field's text) or an array of these for vectors, quaternions and
// arrays. Numbers are doubles: an int64 beyond 2^53 loses digits in JSON, as in JavaScript.

#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include "kernel/literal.h"

namespace leme {
class Field;
}

namespace leme::remote {

// The value readers see (forced where forced); on the simulation thread.
QJsonValue fieldValueJson(const Field& field);
// Path, type, count, unit, kind, description, range, enumeration names, state flag.
QJsonObject fieldMetadataJson(const Field& field);

// A JSON value as a steering literal ("true", "3", "0.25", "TRIAD", "[1,0,0]"). False with a
// message when it cannot be one (an object, null, nested arrays).
bool literalFromJson(const QJsonValue& value, Literal& literal, QString& error);

// True when `text` holds a control character other than a tab. A string literal may hold a
// newline, which would split the journal line it is written on, so a replay would read another
// command or none: remote text is refused with one.
bool hasLineBreakingCharacter(const QString& text);

}  // namespace leme::remote
