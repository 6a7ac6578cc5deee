#pragma once
// Where a scenario's workbench layout lives (docks, splitters, the tree's columns, plots, bound
// widgets). Two places, read in this order, key by key:
//   1. the user's own, under "layouts/<hash of the scenario path>/" in layouts.ini beside the
//      user's settings file (user_layouts.h): what the user left it as last time;
//   2. the scenario's default, `workbench.ini` beside the scenario file (an INI file, so bindings
//      read as text), written by View > Save layout as scenario default and shipped with the
//      scenario, so a colleague opening it sees the panels and widgets its author set up.

#include <QList>
#include <QString>
#include <QStringList>
#include <QVariant>
#include <QVariantMap>
#include <memory>

class QSettings;

namespace leme::gui {

class UserLayouts;

class LayoutStore {
  public:
    static constexpr const char* kDefaultFileName = "workbench.ini";

    explicit LayoutStore(const QString& scenarioPath = QString());
    ~LayoutStore();
    LayoutStore(const LayoutStore&) = delete;
    LayoutStore& operator=(const LayoutStore&) = delete;

    bool isOpen() const { return !scenario_.isEmpty(); }
    QVariant value(const QString& key) const;
    void setValue(const QString& key, const QVariant& value) const;
    // A list of records as an INI array (key/size, key/1/name=value, ...), so each record's
    // values read as text in workbench.ini. Values come back as text (QVariant converts).
    QList<QVariantMap> records(const QString& key) const;
    void setRecords(const QString& key, const QList<QVariantMap>& records) const;
    // A list written by hand as "a, b, c": QSettings reads it as a list, one item as a string.
    static QStringList textList(const QVariant& value);
    // The scenario's default file (it may not exist).
    QString defaultFile() const;
    // Writes every key of the user's layout into the scenario's default file.
    bool saveAsScenarioDefault(QString* error) const;
    // Forgets the user's layout, so the scenario's default applies again.
    void forgetUserLayout() const;
    // What the user's layouts were set to is written on a thread of its own (user_layouts.h):
    // this waits until all of it is in the file.
    static void waitForWrites();

  private:
    QString userGroup() const;
    static UserLayouts& user();
    QSettings* scenarioDefault() const;  // null when the scenario has no default file
    QString scenario_;
    mutable std::unique_ptr<QSettings> default_;
    mutable bool defaultLookedFor_ = false;
};

}  // namespace leme::gui
