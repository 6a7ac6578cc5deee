#include "app/gui/translations.h"

#include <QApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace leme::gui {

void installTranslations(QApplication& application) {
    const QString chosen = QSettings().value(QStringLiteral("language")).toString();
    const QLocale locale = chosen.isEmpty() ? QLocale::system() : QLocale(chosen);
    auto* leme = new QTranslator(&application);
    if (leme->load(locale, QStringLiteral("leme"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
        QApplication::installTranslator(leme);
    }
    auto* qt = new QTranslator(&application);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QApplication::installTranslator(qt);
    }
}

}  // namespace leme::gui
