#include "app/gui/field_history.h"

#include "kernel/field.h"

namespace leme::gui {

namespace {
constexpr std::size_t kNotKept = static_cast<std::size_t>(-1);
}

void FieldHistory::setLayout(const views::FrameLayout* layout) {
    std::lock_guard lock(mutex_);
    layout_ = layout;
    firstColumn_.clear();
    elements_.clear();
    times_.clear();
    values_.clear();
    spacing_ = 0;
    if (!layout) return;
    for (std::size_t f = 0; f < layout->fieldCount(); ++f) {
        const std::size_t count = layout->field(f).count();
        const bool numeric = layout->field(f).elementKind() != ElementKind::Text;
        if (!numeric || count == 0 || count > kMaxElementsPerField) {
            firstColumn_.push_back(kNotKept);
            continue;
        }
        firstColumn_.push_back(elements_.size());
        for (std::size_t e = 0; e < count; ++e) elements_.emplace_back(f, e);
    }
    times_.reserve(kCapacity);
    values_.reserve(kCapacity * elements_.size());
}

void FieldHistory::record(const views::SimulationFrame& frame) {
    if (paused_ || !layout_ || !layout_->holds(frame)) return;
    std::lock_guard lock(mutex_);
    const Nanoseconds t = frame.simulationTime;
    if (!times_.empty() && t < times_.back()) {  // the past was rewritten: start again
        times_.clear();
        values_.clear();
        spacing_ = 0;
    }
    if (!times_.empty() && t - times_.back() < spacing_) return;
    if (!times_.empty() && t == times_.back()) {  // a command between instants: latest wins
        times_.pop_back();
        values_.resize(values_.size() - elements_.size());
    }
    if (times_.size() == kCapacity) decimate();
    times_.push_back(t);
    for (const auto& [field, element] : elements_) {
        values_.push_back(layout_->elementAsDouble(frame, field, element));
    }
}

void FieldHistory::decimate() {
    const std::size_t columns = elements_.size();
    std::size_t kept = 0;
    for (std::size_t s = 0; s < times_.size(); s += 2, ++kept) {
        times_[kept] = times_[s];
        std::copy_n(values_.begin() + std::ptrdiff_t(s * columns), columns,
                    values_.begin() + std::ptrdiff_t(kept * columns));
    }
    times_.resize(kept);
    values_.resize(kept * columns);
    // The kept samples are about twice as far apart; new ones follow at that spacing.
    spacing_ = kept > 1 ? (times_.back() - times_.front()) / Nanoseconds(kept - 1) : spacing_;
}

std::optional<std::size_t> FieldHistory::column(std::size_t fieldIndex, std::size_t element) const {
    if (fieldIndex >= firstColumn_.size() || firstColumn_[fieldIndex] == kNotKept) {
        return std::nullopt;
    }
    const std::size_t c = firstColumn_[fieldIndex] + element;
    if (c >= elements_.size() || elements_[c].first != fieldIndex) return std::nullopt;
    return c;
}

QList<QPointF> FieldHistory::series(std::size_t fieldIndex, std::size_t element) const {
    std::lock_guard lock(mutex_);
    QList<QPointF> points;
    const auto c = column(fieldIndex, element);
    if (!c) return points;
    points.reserve(qsizetype(times_.size()));
    const std::size_t columns = elements_.size();
    for (std::size_t s = 0; s < times_.size(); ++s) {
        points.append(QPointF(nanosecondsToSeconds(times_[s]), values_[s * columns + *c]));
    }
    return points;
}

bool FieldHistory::keeps(std::size_t fieldIndex) const {
    std::lock_guard lock(mutex_);
    return column(fieldIndex, 0).has_value();
}

std::size_t FieldHistory::sampleCount() const {
    std::lock_guard lock(mutex_);
    return times_.size();
}

Nanoseconds FieldHistory::spacing() const {
    std::lock_guard lock(mutex_);
    return spacing_;
}

}  // namespace leme::gui
