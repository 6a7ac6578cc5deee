#include "remote/json_values.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>

#include "kernel/field.h"

namespace leme::remote {

namespace {

QJsonValue elementJson(const Field& field, std::size_t element) {
    switch (field.elementKind()) {
        case ElementKind::Bool:
            return field.elementAsDouble(element) != 0.0;
        case ElementKind::Text:
            return QString::fromStdString(field.elementText(element));
        case ElementKind::Int32:
            if (field.type() == FieldType::Enum) {
                return QString::fromStdString(field.elementText(element));
            }
            return field.elementAsDouble(element);
        case ElementKind::Int64:
        case ElementKind::Double: {
            const double value = field.elementAsDouble(element);
            // JSON has no NaN or infinity: they travel as the text the journal writes.
            if (!std::isfinite(value)) return QString::fromStdString(field.elementText(element));
            return value;
        }
    }
    return {};
}

// A number as the shortest text that reads back to it; integers without an exponent, so an
// int32 field takes it.
std::string numberText(double value) {
    if (std::nearbyint(value) == value && std::fabs(value) < 9.007199254740992e15) {
        return std::to_string(static_cast<long long>(value));
    }
    return formatDouble(value);
}

bool itemText(const QJsonValue& value, std::string& out, QString& error) {
    if (value.isBool()) {
        out = value.toBool() ? "true" : "false";
    } else if (value.isDouble()) {
        out = numberText(value.toDouble());
    } else if (value.isString()) {
        if (hasLineBreakingCharacter(value.toString())) {
            error = QStringLiteral("a string value cannot hold control characters");
            return false;
        }
        const std::string text = value.toString().toStdString();
        // A token (an enumeration name, "nan") as it is; anything else as a quoted string.
        out = parseLiteral(text) && !text.empty() && text.front() != '[' ? text : quoteString(text);
    } else {
        error = QStringLiteral("a value must be a number, a boolean, a string or an array of them");
        return false;
    }
    return true;
}

}  // namespace

QJsonValue fieldValueJson(const Field& field) {
    if (field.count() == 1 && field.type() != FieldType::DoubleArray) return elementJson(field, 0);
    QJsonArray items;
    for (std::size_t e = 0; e < field.count(); ++e) items.append(elementJson(field, e));
    return items;
}

QJsonObject fieldMetadataJson(const Field& field) {
    const FieldMeta& meta = field.meta();
    QJsonObject o{
        {QStringLiteral("path"), QString::fromStdString(field.path())},
        {QStringLiteral("type"),
         QString::fromStdString(fieldTypeName(field.type(), field.count()))},
        {QStringLiteral("count"), static_cast<qint64>(field.count())},
        {QStringLiteral("unit"), QString::fromStdString(meta.unit)},
        {QStringLiteral("kind"), QString::fromLatin1(fieldKindName(meta.kind))},
        {QStringLiteral("description"), QString::fromStdString(meta.description)},
        {QStringLiteral("state"), meta.state},
    };
    if (std::isfinite(meta.min)) o.insert(QStringLiteral("min"), meta.min);
    if (std::isfinite(meta.max)) o.insert(QStringLiteral("max"), meta.max);
    if (!meta.enumNames.empty()) {
        QJsonArray names;
        for (const auto& n : meta.enumNames) names.append(QString::fromStdString(n));
        o.insert(QStringLiteral("enum"), names);
    }
    return o;
}

bool hasLineBreakingCharacter(const QString& text) {
    return std::any_of(text.begin(), text.end(), [](QChar c) {
        return (c.unicode() < 0x20 && c != QLatin1Char('\t')) || c.unicode() == 0x7f;
    });
}

bool literalFromJson(const QJsonValue& value, Literal& literal, QString& error) {
    std::string text;
    if (value.isArray()) {
        text = "[";
        const QJsonArray items = value.toArray();
        for (qsizetype i = 0; i < items.size(); ++i) {
            std::string item;
            if (items[i].isArray() || !itemText(items[i], item, error)) {
                if (items[i].isArray()) error = QStringLiteral("a value cannot hold nested arrays");
                return false;
            }
            text += (i ? "," : "") + item;
        }
        text += "]";
    } else if (!itemText(value, text, error)) {
        return false;
    }
    LiteralError literalError;
    auto parsed = parseLiteral(text, &literalError);
    if (!parsed) {
        error = QString::fromStdString(literalError.message);
        return false;
    }
    literal = *parsed;
    return true;
}

}  // namespace leme::remote
