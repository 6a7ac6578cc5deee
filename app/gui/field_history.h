#pragma once
// The workbench's own recorder of the recent past, so a plot opened late still shows what came
// before: after every instant, on the simulation thread, the numeric elements of every field
// small enough to plot (vectors, quaternions, scalars) are appended. The memory is bounded: when
// it is full, every second sample goes and the spacing between samples doubles, so the whole run
// stays covered at a resolution that halves as it grows (the same trade as an oscilloscope's
// roll mode). A jump back in time (a restored snapshot, a branch) starts the record afresh.

#include <QList>
#include <QPointF>
#include <atomic>
#include <cstddef>
#include <mutex>
#include <optional>
#include <vector>

#include "kernel/sim_time.h"
#include "views/simulation_frame.h"

namespace leme::gui {

class FieldHistory {
  public:
    static constexpr std::size_t kMaxElementsPerField = 16;
    static constexpr std::size_t kCapacity = 4096;  // samples per element before decimating

    // Chooses the elements to keep; call before the simulation runs.
    void setLayout(const views::FrameLayout* layout);
    // On the simulation thread, with a frame just captured.
    void record(const views::SimulationFrame& frame);
    // While a session plays back, the frames are recordings, not the run: they are not kept.
    void setPaused(bool paused) { paused_ = paused; }

    // On any thread: the recorded (time s, value) points of one element, oldest first.
    QList<QPointF> series(std::size_t fieldIndex, std::size_t element) const;
    bool keeps(std::size_t fieldIndex) const;
    std::size_t sampleCount() const;
    Nanoseconds spacing() const;

  private:
    std::optional<std::size_t> column(std::size_t fieldIndex, std::size_t element) const;
    void decimate();

    const views::FrameLayout* layout_ = nullptr;
    std::vector<std::size_t> firstColumn_;                       // per field; npos when not kept
    std::vector<std::pair<std::size_t, std::size_t>> elements_;  // column -> (field, element)
    mutable std::mutex mutex_;
    std::vector<Nanoseconds> times_;
    std::vector<double> values_;  // sample-major: values_[sample * columns + column]
    Nanoseconds spacing_ = 0;
    std::atomic<bool> paused_ = false;
};

}  // namespace leme::gui
