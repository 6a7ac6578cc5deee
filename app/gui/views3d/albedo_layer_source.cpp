#include "app/gui/views3d/albedo_layer_source.h"

#include <QList>
#include <QPointer>
#include <memory>

#include "app/gui/simulation_worker.h"
#include "kernel/simulator.h"
#include "views/3d/orbit_view.h"
#include "views/3d/scene_change.h"

namespace leme::gui::views3d {

namespace {}  // namespace

struct AlbedoLayerSource::LayerCopy {
    int rows = 0;
    int columns = 0;
    QList<float> reflectivity;
    QList<float> sunCosines;
    QList<quint16> visibility;
};

namespace {

// On the simulation thread: the albedo grid as its model's last entry point left it, by the
// kernel's inspection interface (no model class is named here).
Result copyLayer(Simulator& simulator, AlbedoLayerSource::LayerCopy& copy) {
    InspectionTable table;
    if (!simulator.inspect("albedo-grid", table)) {
        return Result::failure("no model of the scenario shows an albedo grid");
    }
    const auto* reflectivity = table.quantity("reflectivity");
    const auto* sunCosines = table.quantity("sun_cosine");
    const auto* visibility = table.quantity("visibility");
    if (!reflectivity || !sunCosines || !visibility) {
        return Result::failure("the albedo grid lacks a quantity the layers draw");
    }
    copy.rows = static_cast<int>(table.rows);
    copy.columns = static_cast<int>(table.columns);
    const auto cells = static_cast<qsizetype>(reflectivity->size());
    copy.reflectivity.reserve(cells);
    copy.sunCosines.reserve(cells);
    copy.visibility.reserve(cells);
    for (std::size_t cell = 0; cell < reflectivity->size(); ++cell) {
        copy.reflectivity << static_cast<float>((*reflectivity)[cell]);
        copy.sunCosines << static_cast<float>((*sunCosines)[cell]);
        copy.visibility << static_cast<quint16>((*visibility)[cell]);
    }
    return Result::success();
}

}  // namespace

AlbedoLayerSource::AlbedoLayerSource(SimulationWorker* worker, views::OrbitView* orbit,
                                     QObject* parent)
    : QObject(parent), worker_(worker), orbit_(orbit) {
    timer_.setInterval(kIntervalMs);
    connect(&timer_, &QTimer::timeout, this, &AlbedoLayerSource::refresh);
    if (!orbit_) return;
    connect(orbit_, &views::OrbitView::albedoLayerVisibilityChanged, this, [this](bool visible) {
        if (visible) {
            refresh();
            timer_.start();
        } else {
            timer_.stop();
        }
    });
    if (orbit_->albedoLayerVisible()) timer_.start();  // shown from the start (no Earth map)
}

void AlbedoLayerSource::refresh() {
    if (!orbit_ || !orbit_->albedoLayerVisible() || pending_ || !worker_->isReady()) return;
    pending_ = true;
    auto copy = std::make_shared<LayerCopy>();
    QPointer<AlbedoLayerSource> self(this);
    worker_->runTask([copy](Simulator& simulator) { return copyLayer(simulator, *copy); },
                     [self, copy](const Result& result) {
                         if (!self) return;
                         self->pending_ = false;
                         self->problem_ = QString::fromStdString(result.message);
                         if (!result.ok) return;
                         self->unapplied_ = copy;
                         self->apply();
                     });
}

void AlbedoLayerSource::apply() {
    if (!unapplied_ || !orbit_) return;
    // The view may be drawing a frame: then the copy waits a moment rather than the GUI.
    const views::SceneChange change(*orbit_, std::try_to_lock);
    if (!change.owns()) {
        QTimer::singleShot(kRetryMs, this, &AlbedoLayerSource::apply);
        return;
    }
    views::AlbedoLayerEntity* layer = orbit_->albedoLayer();
    layer->setGrid(unapplied_->rows, unapplied_->columns, unapplied_->reflectivity);
    layer->setCellState(unapplied_->sunCosines, unapplied_->visibility);
    unapplied_.reset();
    ++refreshes_;
    Q_EMIT refreshed();
}

}  // namespace leme::gui::views3d
