#pragma once
// A scenario's first screen written as text in its workbench.ini, section [arrangement], for when
// the user has no layout of their own yet (QMainWindow's saved state is an opaque blob that no one
// can write or review by hand):
//
//   [arrangement]
//   maximized=true                                 ; the window fills the screen
//   right=AttitudeDock, OrbitDock                  ; side by side, in this order
//   rightShare=0.6                                 ; of the window's width
//   left=BindingDock1, BindingDock2, BindingDock3  ; one above the other
//   leftShare=0.16
//   bottom=EventLogDock, PlotsDock, PlotsDock2     ; side by side
//   bottomShare=0.32                               ; of the window's height
//   top=...                                        ; side by side, as bottom
//   tabbed=ConsoleDock>EventLogDock, HistoryDock>EventLogDock  ; the first a tab of the second
//
// Each name is a dock's object name (View lists them; a bound widget's dock is BindingDockN in the
// order of its bindings). The docks named are shown in their area; those not named keep their
// default place and visibility. An unknown name is reported, never fatal.

#include <QString>
#include <QStringList>

class QMainWindow;

namespace leme::gui {

class LayoutStore;

struct DockArrangement {
    bool maximized = false;
    QStringList left, right, top, bottom;
    QStringList tabbed;  // "Dock>Beside": Dock becomes a tab of Beside, once the areas are placed
    double leftShare = 0, rightShare = 0, topShare = 0, bottomShare = 0;
    QStringList readProblems;  // what read() could not take (a share that is not a number)

    // Nothing to arrange when the store has no [arrangement].
    static DockArrangement read(const LayoutStore& store);
    // Places the docks; returns what could not be done (an unknown dock), one line each.
    QStringList apply(QMainWindow& window) const;
};

}  // namespace leme::gui
