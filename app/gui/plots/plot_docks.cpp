#include "app/gui/plots/plot_docks.h"

#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <algorithm>

#include "app/gui/plots/plot_panel.h"

namespace leme::gui::plots {

PlotDocks::PlotDocks(QMainWindow* window, const FieldHistory* history)
    : QObject(window), window_(window), history_(history) {
    newPlot_ = new QAction(tr("New &plot"), this);
    newPlot_->setToolTip(tr("Open another plot, tabbed with the first"));
    connect(newPlot_, &QAction::triggered, this, [this] {
        PlotPanel* plot = addPlot();
        current_ = plot;
        dockOf(plot)->show();
        dockOf(plot)->raise();
    });
    addPlot();
}

PlotPanel* PlotDocks::addPlot() {
    auto* plot = new PlotPanel(history_, window_);
    const int number = int(plots_.size()) + 1;
    auto* dock = new QDockWidget(number == 1 ? tr("Plots") : tr("Plot %1").arg(number), window_);
    // The first keeps the name earlier layouts saved; the others are numbered.
    dock->setObjectName(number == 1 ? QStringLiteral("PlotsDock")
                                    : QStringLiteral("PlotsDock%1").arg(number));
    dock->setWidget(plot);
    window_->addDockWidget(Qt::BottomDockWidgetArea, dock);
    if (!docks_.empty()) window_->tabifyDockWidget(docks_.front(), dock);
    plot->setFrameLayout(layout_);
    connect(plot, &PlotPanel::activated, this, [this, plot] { current_ = plot; });
    plots_.push_back(plot);
    docks_.push_back(dock);
    if (!current_) current_ = plot;
    Q_EMIT dockAdded(dock);
    return plot;
}

QDockWidget* PlotDocks::dockOf(const PlotPanel* plot) const {
    for (std::size_t i = 0; i < plots_.size(); ++i) {
        if (plots_[i] == plot) return docks_[i];
    }
    return nullptr;
}

bool PlotDocks::plotField(const QString& path) {
    if (!current_->addField(path)) return false;
    QDockWidget* dock = dockOf(current_);
    dock->show();
    dock->raise();
    return true;
}

void PlotDocks::setFrameLayout(const views::FrameLayout* layout) {
    layout_ = layout;
    for (PlotPanel* plot : plots_) plot->setFrameLayout(layout);
}

void PlotDocks::detachForReopen() {
    layout_ = nullptr;
    for (PlotPanel* plot : plots_) plot->detachForReopen();
}

bool PlotDocks::reattach(const views::FrameLayout* layout) {
    for (PlotPanel* plot : plots_) {
        if (!plot->reattach(layout)) return false;
    }
    layout_ = layout;
    return true;
}

void PlotDocks::showFrame(const views::SimulationFrame& frame) {
    if (frozen_) return;
    for (PlotPanel* plot : plots_) {
        if (plot->seriesCount() > 0) plot->showFrame(frame);
    }
}

QVariantList PlotDocks::fieldLists() const {
    QVariantList lists;
    for (const PlotPanel* plot : plots_) lists << plot->fieldPaths();
    return lists;
}

QStringList PlotDocks::restoreFieldLists(const QVariantList& lists) {
    const std::size_t wanted = std::max<std::size_t>(1, std::size_t(lists.size()));
    while (plots_.size() > wanted) {
        delete docks_.back();  // the plot and the dock's menu action go with it
        docks_.pop_back();
        plots_.pop_back();
    }
    current_ = plots_.front();
    for (PlotPanel* plot : plots_) plot->setFrameLayout(layout_);  // no fields left over
    while (plots_.size() < wanted) addPlot();
    QStringList unknown;
    for (std::size_t i = 0; i < plots_.size(); ++i) {
        if (i >= std::size_t(lists.size())) break;
        for (const QString& path : lists[qsizetype(i)].toStringList()) {
            if (!plots_[i]->addField(path)) unknown << path;
        }
    }
    return unknown;
}

}  // namespace leme::gui::plots
