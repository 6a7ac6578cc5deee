#include "app/gui/panels/albedo_layer_source.h"

#include <QList>
#include <QPointer>
#include <memory>

#include "app/gui/simulation_worker.h"
#include "kernel/simulator.h"
#include "models/illumination/albedo.h"
#include "views/3d/orbit_view.h"

namespace leme::gui::panels {

namespace {

struct LayerCopy {
    int rows = 0;
    int columns = 0;
    QList<float> reflectivity;
    QList<float> sunCosines;
    QList<quint16> visibility;
};

// On the simulation thread: the first Albedo model's grid as its last entry point left it.
Result copyLayer(Simulator& simulator, LayerCopy& copy) {
    const models::Albedo* albedo = nullptr;
    for (const auto& model : simulator.models()) {
        albedo = dynamic_cast<const models::Albedo*>(model.get());
        if (albedo) break;
    }
    if (!albedo) return Result::failure("the scenario has no albedo model");
    const models::AlbedoGrid& grid = albedo->grid();
    if (grid.size() == 0) return Result::failure("the albedo grid is not built yet");
    copy.rows = static_cast<int>(grid.latitudeCount());
    copy.columns = static_cast<int>(grid.longitudeCount());
    const Eigen::Vector3d spacecraft = albedo->spacecraftEarthFixed();
    std::array<Eigen::Vector3d, models::Albedo::kSensorCount> normals;
    for (std::size_t i = 0; i < normals.size(); ++i) normals[i] = albedo->sensorNormalEarthFixed(i);
    const auto cells = static_cast<qsizetype>(grid.size());
    copy.reflectivity.reserve(cells);
    copy.sunCosines.reserve(cells);
    copy.visibility.reserve(cells);
    for (std::size_t cell = 0; cell < grid.size(); ++cell) {
        copy.reflectivity << static_cast<float>(grid.reflectivity(cell));
        copy.sunCosines << static_cast<float>(grid.sunCosine(cell));
        // A cell at R n is above the spacecraft's horizon when n . (s - R n) > 0; a sensor sees
        // it when it also lies in front of the sensor's plane (as AlbedoGrid::planeIrradiance).
        const Eigen::Vector3d& n = grid.normal(cell);
        const Eigen::Vector3d toCell = models::AlbedoGrid::kEarthRadius * n - spacecraft;
        quint16 flags = 0;
        if (-n.dot(toCell) > 0.0) {
            flags = views::AlbedoLayerEntity::kSeenBySpacecraft;
            for (std::size_t i = 0; i < normals.size(); ++i) {
                if (normals[i].dot(toCell) > 0.0) flags |= static_cast<quint16>(1u << (1 + i));
            }
        }
        copy.visibility << flags;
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
                         views::AlbedoLayerEntity* layer = self->orbit_->albedoLayer();
                         layer->setGrid(copy->rows, copy->columns, copy->reflectivity);
                         layer->setCellState(copy->sunCosines, copy->visibility);
                         ++self->refreshes_;
                         Q_EMIT self->refreshed();
                     });
}

}  // namespace leme::gui::panels
