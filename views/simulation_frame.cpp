#include "views/simulation_frame.h"

#include <QStringList>
#include <cstring>

#include "kernel/field.h"
#include "kernel/field_string.h"
#include "kernel/simulator.h"

namespace leme::views {

namespace {

template <typename T>
T load(const std::byte* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    return value;
}

}  // namespace

FrameLayout::FrameLayout(const std::vector<Field*>& fields) {
    fields_.assign(fields.begin(), fields.end());
    byteOffsets_.reserve(fields.size());
    elementOffsets_.reserve(fields.size());
    for (const Field* f : fields) {
        byteOffsets_.push_back(valueBytes_);
        elementOffsets_.push_back(elementCount_);
        valueBytes_ += f->byteSize();
        elementCount_ += f->count();
    }
}

void FrameLayout::capture(const Simulator& simulator, SimulationFrame& frame) const {
    frame.simulationTime = simulator.simulationTime();
    frame.instants = simulator.instantsExecuted();
    frame.overruns = simulator.overruns();
    frame.linksRevision = simulator.linksRevision();
    frame.values.resize(valueBytes_);
    frame.forced.resize(elementCount_);
    for (std::size_t i = 0; i < fields_.size(); ++i) {
        const Field& f = *fields_[i];
        std::byte* out = frame.values.data() + byteOffsets_[i];
        unsigned char* forcedOut = frame.forced.data() + elementOffsets_[i];
        if (!f.anyForced()) {
            // The common case in one copy: nothing forced, so memory is what readers see.
            std::memcpy(out, f.data(), f.byteSize());
            std::memset(forcedOut, 0, f.count());
            continue;
        }
        const std::size_t size = elementSize(f.elementKind());
        for (std::size_t e = 0; e < f.count(); ++e) {
            std::memcpy(out + e * size, f.effectiveElement(e), size);
            forcedOut[e] = f.isForced(e) ? 1 : 0;
        }
    }
}

const std::byte* FrameLayout::elementBytes(const SimulationFrame& frame, std::size_t fieldIndex,
                                           std::size_t element) const {
    const Field& f = *fields_[fieldIndex];
    return frame.values.data() + byteOffsets_[fieldIndex] + element * elementSize(f.elementKind());
}

QString FrameLayout::elementText(const SimulationFrame& frame, std::size_t fieldIndex,
                                 std::size_t element) const {
    if (!holds(frame)) return {};
    const Field& f = *fields_[fieldIndex];
    const std::byte* p = elementBytes(frame, fieldIndex, element);
    switch (f.elementKind()) {
        case ElementKind::Bool:
            return load<bool>(p) ? QStringLiteral("true") : QStringLiteral("false");
        case ElementKind::Int32: {
            const auto value = load<std::int32_t>(p);
            const auto& names = f.meta().enumNames;
            if (f.type() == FieldType::Enum && value >= 0 &&
                static_cast<std::size_t>(value) < names.size()) {
                return QString::fromStdString(names[static_cast<std::size_t>(value)]);
            }
            return QString::number(value);
        }
        case ElementKind::Int64:
            return QString::number(load<std::int64_t>(p));
        case ElementKind::Double:
            return QString::fromStdString(formatDouble(load<double>(p)));
        case ElementKind::Text:
            return QString::fromStdString(quoteString(load<FieldString>(p).view()));
    }
    return {};
}

QString FrameLayout::valueText(const SimulationFrame& frame, std::size_t fieldIndex) const {
    const Field& f = *fields_[fieldIndex];
    if (f.isScalar()) return elementText(frame, fieldIndex, 0);
    QStringList items;
    for (std::size_t e = 0; e < f.count(); ++e) items << elementText(frame, fieldIndex, e);
    return QLatin1Char('[') + items.join(QLatin1Char(',')) + QLatin1Char(']');
}

double FrameLayout::elementAsDouble(const SimulationFrame& frame, std::size_t fieldIndex,
                                    std::size_t element) const {
    if (!holds(frame)) return 0.0;
    const std::byte* p = elementBytes(frame, fieldIndex, element);
    switch (fields_[fieldIndex]->elementKind()) {
        case ElementKind::Bool:
            return load<bool>(p) ? 1.0 : 0.0;
        case ElementKind::Int32:
            return load<std::int32_t>(p);
        case ElementKind::Int64:
            return static_cast<double>(load<std::int64_t>(p));
        case ElementKind::Double:
            return load<double>(p);
        case ElementKind::Text:
            return 0.0;  // as Field::elementAsDouble
    }
    return 0.0;
}

bool FrameLayout::isForced(const SimulationFrame& frame, std::size_t fieldIndex,
                           std::size_t element) const {
    return holds(frame) && frame.forced[elementOffsets_[fieldIndex] + element] != 0;
}

bool FrameLayout::anyForced(const SimulationFrame& frame, std::size_t fieldIndex) const {
    for (std::size_t e = 0; e < fields_[fieldIndex]->count(); ++e) {
        if (isForced(frame, fieldIndex, e)) return true;
    }
    return false;
}

}  // namespace leme::views
