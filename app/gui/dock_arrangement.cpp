#include "app/gui/dock_arrangement.h"

#include <QDockWidget>
#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <algorithm>
#include <cmath>

#include "app/gui/layout_store.h"

namespace leme::gui {

namespace {

QStringList names(const LayoutStore& store, const QString& key) {
    return LayoutStore::textList(store.value(QStringLiteral("arrangement/") + key));
}

// A share of the window, 0 (none) when absent; a value that is not a number is a problem.
double share(const LayoutStore& store, const QString& key, QStringList& problems) {
    const QVariant text = store.value(QStringLiteral("arrangement/") + key);
    if (!text.isValid()) return 0.0;
    bool ok = false;
    const double value = text.toDouble(&ok);
    if (ok && std::isfinite(value)) return std::clamp(value, 0.0, 0.9);
    problems << QStringLiteral("[arrangement]: %1=%2 is not a number").arg(key, text.toString());
    return 0.0;
}

}  // namespace

DockArrangement DockArrangement::read(const LayoutStore& store) {
    DockArrangement a;
    a.maximized = store.value(QStringLiteral("arrangement/maximized")).toBool();
    a.left = names(store, QStringLiteral("left"));
    a.right = names(store, QStringLiteral("right"));
    a.top = names(store, QStringLiteral("top"));
    a.bottom = names(store, QStringLiteral("bottom"));
    a.tabbed = names(store, QStringLiteral("tabbed"));
    a.leftShare = share(store, QStringLiteral("leftShare"), a.readProblems);
    a.rightShare = share(store, QStringLiteral("rightShare"), a.readProblems);
    a.topShare = share(store, QStringLiteral("topShare"), a.readProblems);
    a.bottomShare = share(store, QStringLiteral("bottomShare"), a.readProblems);
    return a;
}

QStringList DockArrangement::apply(QMainWindow& window) const {
    QStringList problems = readProblems;
    if (maximized) {
        // Also without a window manager (Xvfb), where showMaximized alone does nothing.
        if (QScreen* screen = window.screen() ? window.screen() : QGuiApplication::primaryScreen())
            window.setGeometry(screen->availableGeometry());
        window.setWindowState(window.windowState() | Qt::WindowMaximized);
    }
    struct Area {
        const QStringList& docks;
        Qt::DockWidgetArea area;
        Qt::Orientation along;  // how the docks of the area follow each other
        double share;
        Qt::Orientation sized;  // the window dimension the share is of
    };
    const Area areas[] = {
        {left, Qt::LeftDockWidgetArea, Qt::Vertical, leftShare, Qt::Horizontal},
        {right, Qt::RightDockWidgetArea, Qt::Horizontal, rightShare, Qt::Horizontal},
        {top, Qt::TopDockWidgetArea, Qt::Horizontal, topShare, Qt::Vertical},
        {bottom, Qt::BottomDockWidgetArea, Qt::Horizontal, bottomShare, Qt::Vertical},
    };
    for (const Area& area : areas) {
        QList<QDockWidget*> placed;
        for (const QString& name : area.docks) {
            auto* dock = window.findChild<QDockWidget*>(name);
            if (!dock) {
                problems << QStringLiteral("[arrangement]: no dock named %1").arg(name);
                continue;
            }
            dock->setFloating(false);
            if (placed.isEmpty()) {
                window.addDockWidget(area.area, dock);
            } else {
                window.splitDockWidget(placed.back(), dock, area.along);
            }
            dock->show();
            placed << dock;
        }
        if (placed.isEmpty()) continue;
        // The first dock of a side-by-side row is the large one (the attitude view).
        const int extent = area.sized == Qt::Horizontal ? window.width() : window.height();
        if (area.share > 0) {
            window.resizeDocks({placed.front()}, {int(area.share * extent)}, area.sized);
        }
        // A column: each dock as high as what it shows asks, as far as there is room (a dock's
        // contents scroll, so without this one was squeezed under its widget's minimum).
        if (area.along == Qt::Vertical && placed.size() > 1) {
            QList<int> heights;
            for (const QDockWidget* dock : placed) heights << dock->sizeHint().height();
            window.resizeDocks(placed, heights, Qt::Vertical);
        }
        // A row along the bottom or the top: equal widths.
        if (area.along == Qt::Horizontal && placed.size() > 1 && area.sized == Qt::Vertical) {
            window.resizeDocks(placed,
                               QList<int>(placed.size(), window.width() / int(placed.size())),
                               Qt::Horizontal);
        }
        if (area.along == Qt::Horizontal && placed.size() > 1 && area.sized == Qt::Horizontal) {
            const int total = int(area.share * extent);
            QList<int> widths;
            widths << total * 3 / 5;
            for (qsizetype i = 1; i < placed.size(); ++i)
                widths << total * 2 / 5 / int(placed.size() - 1);
            window.resizeDocks(placed, widths, Qt::Horizontal);
        }
    }
    for (const QString& pair : tabbed) {
        const QStringList both = pair.split(QLatin1Char('>'));
        auto* dock = both.size() == 2 ? window.findChild<QDockWidget*>(both[0].trimmed()) : nullptr;
        auto* beside =
            both.size() == 2 ? window.findChild<QDockWidget*>(both[1].trimmed()) : nullptr;
        if (!dock || !beside) {
            problems
                << QStringLiteral("[arrangement] tabbed: %1 is not two docks as A>B").arg(pair);
            continue;
        }
        window.tabifyDockWidget(beside, dock);
        beside->raise();
    }
    return problems;
}

}  // namespace leme::gui
