#pragma once
// A dock's contents in a scroll area, so a dock can be made smaller than they are and they
// scroll. A QMainWindow takes the minimum sizes of its docks for its own: with enough docks open
// in one column (a few bound widgets beside the share and scripts panels) the window grew past
// the screen, out of the user's sight, and each growth made a new backing store, whose first
// paint was 60 to 80 ms of the GUI thread in page faults (leme-soak, perf).

class QScrollArea;
class QWidget;

namespace leme::gui {

// `content` is kept at its minimum size or more; the area (parentless, for QDockWidget::
// setWidget) asks for no more than a scroll area's own small minimum.
QScrollArea* scrollingDockContent(QWidget* content);

}  // namespace leme::gui
