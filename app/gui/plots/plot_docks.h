#pragma once
// The workbench's plots: the first "Plots" dock and any number more (View > New plot), each a
// PlotPanel in its own dock tabbed with the first. The model tree's "Plot" action goes to the
// plot the user worked with last. Which fields each plot shows is part of the layout.

#include <QObject>
#include <QStringList>
#include <QVariantList>
#include <vector>

#include "views/simulation_frame.h"

class QAction;
class QDockWidget;
class QMainWindow;

namespace leme::gui {
class FieldHistory;
}

namespace leme::gui::plots {

class PlotPanel;

class PlotDocks : public QObject {
    Q_OBJECT
  public:
    PlotDocks(QMainWindow* window, const FieldHistory* history);

    PlotPanel* first() const { return plots_.front(); }
    QDockWidget* firstDock() const { return docks_.front(); }
    PlotPanel* current() const { return current_; }
    const std::vector<PlotPanel*>& plots() const { return plots_; }
    QDockWidget* dockOf(const PlotPanel* plot) const;
    QAction* newPlotAction() const { return newPlot_; }

    PlotPanel* addPlot();
    // Into the current plot, whose dock is shown; false when the field cannot be plotted.
    bool plotField(const QString& path);

    void setFrameLayout(const views::FrameLayout* layout);
    // The same scenario opened again (a branch): each plot keeps its series for the new run
    // (PlotPanel::detachForReopen), then takes its layout if it has every field plotted.
    void detachForReopen();
    bool reattach(const views::FrameLayout* layout);
    void showFrame(const views::SimulationFrame& frame);
    // While a session plays back, the plots keep the live run instead of the recording's frames.
    void setFrozen(bool frozen) { frozen_ = frozen; }

    // The fields of every plot (a list of string lists), and back: restoring makes exactly the
    // plots the layout names (at least one), so QMainWindow::restoreState finds their docks.
    QVariantList fieldLists() const;
    // Returns the paths that could not be plotted (no such field or element, too many elements).
    QStringList restoreFieldLists(const QVariantList& lists);

  Q_SIGNALS:
    void dockAdded(QDockWidget* dock);  // for the View menu

  private:
    QMainWindow* window_;
    const FieldHistory* history_;
    const views::FrameLayout* layout_ = nullptr;
    std::vector<PlotPanel*> plots_;
    std::vector<QDockWidget*> docks_;
    PlotPanel* current_ = nullptr;
    bool frozen_ = false;
    QAction* newPlot_;
};

}  // namespace leme::gui::plots
