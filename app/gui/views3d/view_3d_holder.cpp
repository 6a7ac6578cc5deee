#include "app/gui/views3d/view_3d_holder.h"

#include <QVBoxLayout>

#include "views/3d/scene_3d_widget.h"

namespace leme::gui::views3d {

View3DHolder::View3DHolder(views::Scene3DWidget* view, QWidget* parent)
    : QWidget(parent), view_(view) {
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(0, 0, 0, 0);
    box->addWidget(view_);
    connect(view_, &views::Scene3DWidget::frameShown, this, &View3DHolder::frameCaptured);
}

QImage View3DHolder::lastFrame() const { return view_->lastFrame(); }

void View3DHolder::captureNow() { view_->requestFrame(); }

}  // namespace leme::gui::views3d
