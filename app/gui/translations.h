#pragma once
// Picks the interface language: the "language" setting when there is one, else the system locale,
// and installs the compiled .qm (embedded under :/i18n) plus Qt's own strings.

class QApplication;

namespace leme::gui {

void installTranslations(QApplication& application);

}  // namespace leme::gui
