#include "app/gui/scrolling_dock_content.h"

#include <QFrame>
#include <QScrollArea>

namespace leme::gui {

namespace {
constexpr int kMinimumWidth = 60;
constexpr int kMinimumHeight = 24;
}  // namespace

QScrollArea* scrollingDockContent(QWidget* content) {
    auto* area = new QScrollArea;
    area->setFrameShape(QFrame::NoFrame);
    area->setWidgetResizable(true);  // the content fills the dock when there is room
    area->setWidget(content);
    // Less than a scroll area's own minimum (its two scroll bars): a dozen docks in a column
    // still fit a screen, each squeezed to its title and a strip of what it shows.
    area->setMinimumSize(kMinimumWidth, kMinimumHeight);
    return area;
}

}  // namespace leme::gui
