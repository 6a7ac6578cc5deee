#include "app/gui/layout_store.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace leme::gui {

LayoutStore::LayoutStore(const QString& scenarioPath) : scenario_(scenarioPath) {}

LayoutStore::~LayoutStore() = default;

QSettings& LayoutStore::user() const {
    if (!user_) user_ = std::make_unique<QSettings>();
    return *user_;
}

QSettings* LayoutStore::scenarioDefault() const {
    if (!defaultLookedFor_) {
        defaultLookedFor_ = true;
        if (QFileInfo::exists(defaultFile()))
            default_ = std::make_unique<QSettings>(defaultFile(), QSettings::IniFormat);
    }
    return default_.get();
}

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
    const QString userKey = userGroup() + key;
    if (user().contains(userKey)) return user().value(userKey);
    QSettings* fallback = scenarioDefault();
    return fallback ? fallback->value(key) : QVariant();
}

void LayoutStore::setValue(const QString& key, const QVariant& value) const {
    if (!isOpen()) return;
    // An unchanged value is not set: a set one writes the file again (a few ms), and most saves
    // (each branch's reload saves the layout) change nothing.
    const QString userKey = userGroup() + key;
    if (user().contains(userKey) && user().value(userKey) == value) return;
    user().setValue(userKey, value);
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
    if (user().contains(userGroup() + key + QStringLiteral("/size"))) {
        return readRecords(user(), userGroup() + key);
    }
    QSettings* fallback = scenarioDefault();
    return fallback ? readRecords(*fallback, key) : QList<QVariantMap>();
}

void LayoutStore::setRecords(const QString& key, const QList<QVariantMap>& records) const {
    if (!isOpen()) return;
    QSettings& settings = user();
    if (settings.contains(userGroup() + key + QStringLiteral("/size")) &&
        readRecords(settings, userGroup() + key) == records)
        return;  // unchanged, as in setValue
    settings.remove(userGroup() + key);
    settings.beginWriteArray(userGroup() + key, int(records.size()));
    for (int i = 0; i < records.size(); ++i) {
        settings.setArrayIndex(i);
        for (auto it = records[i].begin(); it != records[i].end(); ++it) {
            settings.setValue(it.key(), it.value());
        }
    }
    settings.endArray();
}

bool LayoutStore::saveAsScenarioDefault(QString* error) const {
    QSettings& settings = user();
    settings.beginGroup(userGroup());
    const QStringList keys = settings.allKeys();
    QSettings file(defaultFile(), QSettings::IniFormat);
    file.clear();
    for (const QString& key : keys) file.setValue(key, settings.value(key));
    settings.endGroup();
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
    if (isOpen()) user().remove(userGroup().chopped(1));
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
