#include "app/gui/delayed_progress.h"

#include <QProgressDialog>

namespace leme::gui {

DelayedProgress::DelayedProgress(QWidget* window) : QObject(window), window_(window) {
    timer_.setSingleShot(true);
    timer_.setInterval(kShownAfterMs);
    connect(&timer_, &QTimer::timeout, this, &DelayedProgress::show);
}

DelayedProgress::~DelayedProgress() { finish(); }

void DelayedProgress::start(const QString& text) {
    text_ = text;
    if (dialog_) return dialog_->setLabelText(text);
    timer_.start();
}

void DelayedProgress::finish() {
    timer_.stop();
    delete dialog_.data();
}

void DelayedProgress::show() {
    dialog_ = new QProgressDialog(text_, QString(), 0, 0, window_);  // busy: no known end
    dialog_->setWindowTitle(tr("Leme"));
    dialog_->setMinimumDuration(0);
    dialog_->setWindowModality(Qt::WindowModal);
    dialog_->setValue(0);
}

}  // namespace leme::gui
