#include "views/3d/panel_editor.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DRender/QCamera>
#include <algorithm>
#include <cmath>

#include "views/3d/attitude_view.h"
#include "views/3d/unlit_material.h"

namespace leme::views {

const QColor PanelEditor::kHandleColour(40, 230, 70);  // green, as the thesis' Fig 6.11-b

namespace {

constexpr float kHandleSide = 0.09f;  // m

}  // namespace

PanelEditor::PanelEditor(AttitudeView* view, Qt3DCore::QEntity* body)
    : QObject(view), view_(view), root_(new Qt3DCore::QEntity(body)) {
    for (auto& panel : handles_) {
        for (auto& handle : panel) {
            auto* entity = new Qt3DCore::QEntity(root_);
            auto* mesh = new Qt3DExtras::QCuboidMesh;
            mesh->setXExtent(kHandleSide);
            mesh->setYExtent(kHandleSide);
            mesh->setZExtent(kHandleSide);
            handle = new Qt3DCore::QTransform;
            entity->addComponent(mesh);
            entity->addComponent(handle);
            entity->addComponent(new UnlitMaterial(kHandleColour));
        }
    }
    root_->setEnabled(false);
}

QString PanelEditor::dimensionName(Dimension dimension) {
    switch (dimension) {
        case Dimension::Offset:
            return tr("offset");
        case Dimension::Width:
            return tr("width");
        case Dimension::Height:
            return tr("height");
    }
    return {};
}

void PanelEditor::setEnabled(bool enabled) {
    enabled_ = enabled;
    if (!enabled) drag_.reset();
    root_->setEnabled(enabled);
    placeHandles();
}

void PanelEditor::setGridStep(double metres) { gridStep_ = std::max(0.001, metres); }

QVector3D PanelEditor::handlePosition(std::size_t panel, Dimension dimension) const {
    const PanelPlacement& p = view_->panel(panel);
    const auto side = static_cast<float>(p.side);
    switch (dimension) {
        case Dimension::Offset:
            return {0.0f, side * static_cast<float>(p.offset), 0.0f};
        case Dimension::Width:
            return {0.0f, side * static_cast<float>(p.offset + p.width), 0.0f};
        case Dimension::Height:
            return p.centre() + 0.5f * static_cast<float>(p.height) * p.heightAxis();
    }
    return {};
}

QVector3D PanelEditor::handleAxis(std::size_t panel, Dimension dimension) const {
    const PanelPlacement& p = view_->panel(panel);
    if (dimension == Dimension::Height) return p.heightAxis();
    return {0.0f, static_cast<float>(p.side), 0.0f};
}

QPointF PanelEditor::handleInWindow(std::size_t panel, Dimension dimension) const {
    const QVector3D world = view_->bodyToWorld(handlePosition(panel, dimension));
    return view_->projectToFrame(world, view_->surfaceWidget()->size());
}

void PanelEditor::placeHandles() {
    if (!enabled_) return;
    for (std::size_t i = 0; i < handles_.size(); ++i) {
        for (int d = 0; d < kDimensionCount; ++d) {
            handles_[i][static_cast<std::size_t>(d)]->setTranslation(
                handlePosition(i, static_cast<Dimension>(d)));
        }
    }
}

double PanelEditor::valueAt(const PanelPlacement& placement, Dimension dimension,
                            const QVector3D& body) const {
    double value = 0.0;
    switch (dimension) {
        case Dimension::Offset:
            value = placement.side * double{body.y()};
            break;
        case Dimension::Width:
            value = placement.side * double{body.y()} - placement.offset;
            break;
        case Dimension::Height:
            value = 2.0 * double{QVector3D::dotProduct(body - placement.centre(),
                                                       placement.heightAxis())};
            break;
    }
    // On the user's grid; an offset may reach the body, a size keeps a sliver.
    value = std::round(value / gridStep_) * gridStep_;
    const double minimum = dimension == Dimension::Offset ? 0.0 : std::max(kMinimumSize, gridStep_);
    return std::max(minimum, value);
}

PanelPlacement PanelEditor::withValue(PanelPlacement placement, Dimension dimension,
                                      double value) const {
    switch (dimension) {
        case Dimension::Offset:
            placement.offset = value;
            break;
        case Dimension::Width:
            placement.width = value;
            break;
        case Dimension::Height:
            placement.height = value;
            break;
    }
    return placement;
}

double PanelEditor::dragValue(const QPointF& point) const {
    // The point of the handle's axis nearest to the mouse ray, both in the body frame.
    QVector3D origin, direction;
    view_->rayThrough(point, origin, direction);
    const QQuaternion toBody = view_->attitude().conjugated();
    origin = toBody.rotatedVector(origin);
    direction = toBody.rotatedVector(direction);
    const PanelPlacement& start = drag_->start;
    const QVector3D anchor = [&] {
        switch (drag_->dimension) {
            case Dimension::Offset:
            case Dimension::Width:
                return QVector3D();
            case Dimension::Height:
                return start.centre();
        }
        return QVector3D();
    }();
    const QVector3D axis = drag_->dimension == Dimension::Height
                               ? start.heightAxis()
                               : QVector3D(0.0f, static_cast<float>(start.side), 0.0f);
    const QVector3D w = anchor - origin;
    const float b = QVector3D::dotProduct(axis, direction);
    const float denominator = 1.0f - b * b;
    if (denominator < 1e-6f) return drag_->value;  // looking along the axis: keep the value
    const float t =
        (b * QVector3D::dotProduct(w, direction) - QVector3D::dotProduct(w, axis)) / denominator;
    return valueAt(start, drag_->dimension, anchor + t * axis);
}

bool PanelEditor::press(const QPointF& point) {
    if (!enabled_) return false;
    double best = kPickRadius;
    for (std::size_t i = 0; i < handles_.size(); ++i) {
        for (int d = 0; d < kDimensionCount; ++d) {
            const auto dimension = static_cast<Dimension>(d);
            const QPointF delta = handleInWindow(i, dimension) - point;
            const double distance = std::hypot(delta.x(), delta.y());
            if (distance >= best) continue;
            best = distance;
            const PanelPlacement& p = view_->panel(i);
            const double value = dimension == Dimension::Offset  ? p.offset
                                 : dimension == Dimension::Width ? p.width
                                                                 : p.height;
            drag_ = Drag{i, dimension, p, value};
        }
    }
    return drag_.has_value();
}

bool PanelEditor::move(const QPointF& point) {
    if (!drag_) return false;
    drag_->value = dragValue(point);
    view_->previewPanel(drag_->panel, withValue(drag_->start, drag_->dimension, drag_->value));
    placeHandles();
    Q_EMIT dragged(drag_->panel, drag_->dimension, drag_->value);
    return true;
}

bool PanelEditor::release(const QPointF& point) {
    if (!drag_) return false;
    move(point);
    const Drag done = *drag_;
    drag_.reset();
    Q_EMIT edited(done.panel, done.dimension, done.value);
    return true;
}

}  // namespace leme::views
