#include "app/gui/layout_store.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace leme::gui {

LayoutStore::LayoutStore(const QString& scenarioPath) : scenario_(scenarioPath) {}

QString LayoutStore::userGroup() const {
    // Hashed because QSettings keys treat '/' as groups.
    const QByteArray hash =
        QCryptographicHash::hash(scenario_.toUtf8(), QCryptographicHash::Sha1).toHex().left(16);
    return QStringLiteral("layouts/") + QString::fromLatin1(hash) + QLatin1Char('/');
}

QString LayoutStore::defaultFile() const {
    const QFileInfo info(scenario_);
    const QDir folder = info.isDir() ? QDir(info.absoluteFilePath()) : info.absoluteDir();
    return folder.filePath(QString::fromLatin1(kDefaultFileName));
}

QVariant LayoutStore::value(const QString& key) const {
    if (!isOpen()) return {};
    QSettings user;
    const QString userKey = userGroup() + key;
    if (user.contains(userKey)) return user.value(userKey);
    if (!QFileInfo::exists(defaultFile())) return {};
    QSettings scenarioDefault(defaultFile(), QSettings::IniFormat);
    return scenarioDefault.value(key);
}

void LayoutStore::setValue(const QString& key, const QVariant& value) const {
    if (isOpen()) QSettings().setValue(userGroup() + key, value);
}

bool LayoutStore::saveAsScenarioDefault(QString* error) const {
    QSettings user;
    user.beginGroup(userGroup());
    const QStringList keys = user.allKeys();
    QSettings file(defaultFile(), QSettings::IniFormat);
    file.clear();
    for (const QString& key : keys) file.setValue(key, user.value(key));
    file.sync();
    if (file.status() != QSettings::NoError) {
        if (error)
            *error =
                QCoreApplication::translate("LayoutStore", "cannot write %1").arg(defaultFile());
        return false;
    }
    return true;
}

void LayoutStore::forgetUserLayout() const {
    if (isOpen()) QSettings().remove(userGroup().chopped(1));
}

}  // namespace leme::gui
