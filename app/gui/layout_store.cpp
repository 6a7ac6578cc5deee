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

namespace {
QList<QVariantMap> readRecords(QSettings& settings, const QString& key) {
    QList<QVariantMap> list;
    const int size = settings.beginReadArray(key);
    for (int i = 0; i < size; ++i) {
        settings.setArrayIndex(i);
        QVariantMap record;
        for (const QString& name : settings.childKeys()) record[name] = settings.value(name);
        list << record;
    }
    settings.endArray();
    return list;
}
}  // namespace

QList<QVariantMap> LayoutStore::records(const QString& key) const {
    if (!isOpen()) return {};
    QSettings user;
    if (user.contains(userGroup() + key + QStringLiteral("/size"))) {
        return readRecords(user, userGroup() + key);
    }
    if (!QFileInfo::exists(defaultFile())) return {};
    QSettings scenarioDefault(defaultFile(), QSettings::IniFormat);
    return readRecords(scenarioDefault, key);
}

void LayoutStore::setRecords(const QString& key, const QList<QVariantMap>& records) const {
    if (!isOpen()) return;
    QSettings user;
    user.remove(userGroup() + key);
    user.beginWriteArray(userGroup() + key, int(records.size()));
    for (int i = 0; i < records.size(); ++i) {
        user.setArrayIndex(i);
        for (auto it = records[i].begin(); it != records[i].end(); ++it) {
            user.setValue(it.key(), it.value());
        }
    }
    user.endArray();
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

QStringList LayoutStore::textList(const QVariant& value) {
    QStringList list = value.typeId() == QMetaType::QStringList
                           ? value.toStringList()
                           : value.toString().split(QLatin1Char(','), Qt::SkipEmptyParts);
    for (QString& item : list) item = item.trimmed();
    list.removeAll(QString());
    return list;
}

}  // namespace leme::gui
