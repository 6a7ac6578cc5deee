#include "app/gui/layout_store.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QSettings>

#include "app/gui/user_layouts.h"

namespace leme::gui {

LayoutStore::LayoutStore(const QString& scenarioPath) : scenario_(scenarioPath) {}

LayoutStore::~LayoutStore() = default;

UserLayouts& LayoutStore::user() { return UserLayouts::instance(); }

void LayoutStore::waitForWrites() { user().waitForWrites(); }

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
    user().setValue(userGroup() + key, value);  // an unchanged value writes nothing
    user().changesComplete();
}

namespace {

// An INI array as QSettings writes one: key/size, then key/1/name=value, key/2/..., 1-based.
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

QList<QVariantMap> readRecords(const UserLayouts& layouts, const QString& key) {
    QList<QVariantMap> list;
    const int size = layouts.value(key + QStringLiteral("/size")).toInt();
    for (int i = 1; i <= size; ++i) {
        const QString item = key + QLatin1Char('/') + QString::number(i);
        QVariantMap record;
        for (const QString& name : layouts.keysUnder(item)) {
            record[name] = layouts.value(item + QLatin1Char('/') + name);
        }
        list << record;
    }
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
    UserLayouts& layouts = user();
    const QString array = userGroup() + key;
    if (layouts.contains(array + QStringLiteral("/size")) && readRecords(layouts, array) == records)
        return;  // unchanged, as in setValue
    layouts.remove(array);
    layouts.setValue(array + QStringLiteral("/size"), int(records.size()));
    for (int i = 0; i < records.size(); ++i) {
        const QString item = array + QLatin1Char('/') + QString::number(i + 1) + QLatin1Char('/');
        for (auto it = records[i].begin(); it != records[i].end(); ++it) {
            layouts.setValue(item + it.key(), it.value());
        }
    }
    layouts.changesComplete();
}

bool LayoutStore::saveAsScenarioDefault(QString* error) const {
    const UserLayouts& layouts = user();
    const QString group = userGroup().chopped(1);
    QSettings file(defaultFile(), QSettings::IniFormat);
    file.clear();
    for (const QString& key : layouts.keysUnder(group))
        file.setValue(key, layouts.value(group + QLatin1Char('/') + key));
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
    if (!isOpen()) return;
    user().remove(userGroup().chopped(1));
    user().changesComplete();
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
