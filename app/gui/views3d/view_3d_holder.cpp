#include "app/gui/views3d/view_3d_holder.h"

#include <QCoreApplication>
#include <QPainter>
#include <QTimer>
#include <QVBoxLayout>
#include <Qt3DRender/QRenderCaptureReply>

#include "views/3d/scene_3d_widget.h"

namespace leme::gui::views3d {

View3DHolder::View3DHolder(views::Scene3DWidget* view, QWidget* parent)
    : QWidget(parent), view_(view) {
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(0, 0, 0, 0);
    box->addWidget(view_);
    timer_ = new QTimer(this);
    timer_->setInterval(kCaptureMs);
    connect(timer_, &QTimer::timeout, this, &View3DHolder::capture);
    if (QCoreApplication::instance()->property("leme.screenshot").toBool()) timer_->start();
}

void View3DHolder::captureNow() { capture(); }

void View3DHolder::capture() {
    if (pending_ || !isVisible() || view_->width() < 2 || view_->height() < 2) return;
    pending_ = view_->requestCapture();
    if (!pending_) return;
    connect(pending_, &Qt3DRender::QRenderCaptureReply::completed, this, [this] {
        lastFrame_ = pending_->image();
        pending_->deleteLater();
        pending_ = nullptr;
        update();
        Q_EMIT frameCaptured();
    });
}

void View3DHolder::paintEvent(QPaintEvent*) {
    if (lastFrame_.isNull()) return;
    // Where the native surface sits (under the view's toolbar), so the copy lines up with it.
    QWidget* surface = view_->surfaceWidget();
    const QRect target(surface->mapTo(this, QPoint()), surface->size());
    QPainter painter(this);
    painter.drawImage(target, lastFrame_);
}

}  // namespace leme::gui::views3d
