// Power-cut safety of the workbench's settings (issue 21): a scenario's layout and bindings in the
// user's layouts.ini (written whole on a thread of its own, user_layouts.h), and the scenario's
// workbench.ini, written through LayoutStore as the workbench writes them (bindings go in as
// "bindings/state", plots as a record list). Qt writes a settings file to a temporary and renames
// it (QSaveFile); these tests hold it to that. Each survivor is read in a fresh process, as the
// next start of the workbench would read it.

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QFileInfo>
#include <QSettings>
#include <algorithm>
#include <iostream>

#include "app/gui/layout_store.h"
#include "app/gui/user_layouts.h"
#include "tests/reliability/kill_at_random.h"
#include "tests/reliability/power_cut_support.h"

namespace leme::testing {

namespace {

namespace fs = std::filesystem;
using gui::LayoutStore;

// Version k of what the workbench stores: a window state of a few kilobytes, and k % 5 + 1 plots.
QByteArray bindingState(int k) {
    return "state " + QByteArray::number(k) + ' ' + QByteArray(3000, char('a' + k % 26));
}

QList<QVariantMap> plots(int k) {
    QList<QVariantMap> list;
    for (int i = 0; i <= k % 5; ++i) {
        list << QVariantMap{
            {QStringLiteral("version"), k},
            {QStringLiteral("series"), QStringLiteral("SCDynamics.SCDyn_Y_Rate_B[%1]").arg(i)}};
    }
    return list;
}

void useSettingsIn(const fs::path& folder) {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                       QString::fromStdString(folder.string()));
}

void writeVersion(const LayoutStore& store, int k) {
    store.setValue(QStringLiteral("bindings/state"), bindingState(k));
    store.setRecords(QStringLiteral("plots"), plots(k));
}

// The version a store reads, checked whole: "" and `version` set, or what is wrong.
std::string readVersion(const LayoutStore& store, int& version) {
    const QByteArray state = store.value(QStringLiteral("bindings/state")).toByteArray();
    version = state.split(' ').value(1).toInt();
    if (state != bindingState(version)) {
        return "bindings/state is not a whole version (" + std::to_string(state.size()) + " bytes)";
    }
    const QList<QVariantMap> read = store.records(QStringLiteral("plots"));
    const int plotVersion = read.isEmpty() ? -1 : read[0].value(QStringLiteral("version")).toInt();
    // Written after the state, so they may be older, but whole.
    if (plotVersion < 0 || plotVersion > version) {
        return "plots of version " + std::to_string(plotVersion) + " with state " +
               std::to_string(version);
    }
    const QList<QVariantMap> expected = plots(plotVersion);
    if (read.size() != expected.size()) return "plots cut short";
    for (qsizetype i = 0; i < read.size(); ++i) {
        for (auto it = expected[i].begin(); it != expected[i].end(); ++it) {
            if (read[i].value(it.key()).toString() != it.value().toString()) {
                return "plot " + std::to_string(i) + " differs";
            }
        }
    }
    return "";
}

// readVersion in a child whose user settings are in `userFolder` (empty: workbench.ini is read).
std::string readInFreshProcess(const fs::path& userFolder, const QString& scenario, int& version) {
    const std::string answer = checkInChild([&] {
        useSettingsIn(userFolder);
        int v = 0;
        const std::string error = readVersion(LayoutStore(scenario), v);
        return error.empty() ? "version " + std::to_string(v) : error;
    });
    if (answer.rfind("version ", 0) != 0) return answer;
    version = std::stoi(answer.substr(8));
    return "";
}

}  // namespace

TEST(PowerCut, LayoutAndBindingsAreThePreviousOrANewVersion) {
    const ScratchFolder dir("settings");
    const fs::path user = dir / "user", emptyUser = dir / "no-user";
    const QString scenario = QString::fromStdString((dir / "scenario").string());
    fs::create_directories(dir / "scenario");
    QCoreApplication::setOrganizationName(QStringLiteral("leme-power-cut"));
    QCoreApplication::setApplicationName(QStringLiteral("leme"));
    // This process never opens a QSettings: each child starts with Qt's cache empty.
    ASSERT_EQ(checkInChild([&] {
                  useSettingsIn(user);
                  const LayoutStore store(scenario);
                  writeVersion(store, 0);
                  QString error;
                  const bool saved = store.saveAsScenarioDefault(&error);
                  LayoutStore::waitForWrites();  // the process ends with _Exit
                  return saved ? "" : error.toStdString();
              }),
              "");

    KillAtRandom killer(2109);
    int lastUser = 0, lastDefault = 0;
    for (int kill = 0; kill < kKills; ++kill) {
        std::string error;
        ASSERT_TRUE(killer.killForked(
            std::chrono::milliseconds(150),  // a synced write of each file: about 30 ms
            [&](const std::function<void()>& ready) {
                useSettingsIn(user);
                ready();
                // Past both files' versions: the user's layouts are written on their own thread,
                // so they may be older than the scenario's default saved after them.
                for (int k = std::max(lastUser, lastDefault) + 1;; ++k) {
                    // A store a save, as the workbench does: what it set is written as it goes.
                    const LayoutStore store(scenario);
                    writeVersion(store, k);
                    store.saveAsScenarioDefault(nullptr);  // View > Save layout as default
                }
            },
            error))
            << error;
        // The user's own settings, and the scenario's default as a user without any reads it.
        int got = 0;
        ASSERT_EQ(readInFreshProcess(user, scenario, got), "") << "kill " << kill << ": user";
        EXPECT_GE(got, lastUser);
        lastUser = got;
        ASSERT_EQ(readInFreshProcess(emptyUser, scenario, got), "")
            << "kill " << kill << ": " << (dir / "scenario" / "workbench.ini").string();
        EXPECT_GE(got, lastDefault);
        lastDefault = got;
    }
    std::cout << "settings: " << killer.killed() << " kills, the user's at version " << lastUser
              << ", workbench.ini at " << lastDefault << "\n";
    EXPECT_GE(killer.killed(), kKills / 2);
    EXPECT_GT(lastUser, 0);
    EXPECT_GT(lastDefault, 0);
}

// The layouts have a file of their own, written on a thread of its own (user_layouts.h): what a
// user's settings file held under "layouts/" from before is read from there once, and each
// process after reads it from layouts.ini; a value set is read back at once in the process.
TEST(UserLayouts, TheOldSettingsFilesLayoutsMoveToLayoutsIniWhole) {
    const ScratchFolder dir("layouts");
    const fs::path user = dir / "user";
    QCoreApplication::setOrganizationName(QStringLiteral("leme-power-cut"));
    QCoreApplication::setApplicationName(QStringLiteral("leme"));
    ASSERT_EQ(checkInChild([&] {
                  useSettingsIn(user);
                  QSettings old;
                  old.setValue(QStringLiteral("layouts/abc/window/state"), QByteArray("\x01\x02"));
                  old.setValue(QStringLiteral("layouts/abc/plots/size"), 1);
                  old.setValue(QStringLiteral("layouts/abc/plots/1/series"), QStringLiteral("x"));
                  old.setValue(QStringLiteral("recentFiles"), QStringList{QStringLiteral("a")});
                  old.sync();
                  return old.status() == QSettings::NoError ? "" : "not written";
              }),
              "");
    ASSERT_EQ(checkInChild([&] {
                  useSettingsIn(user);
                  gui::UserLayouts& layouts = gui::UserLayouts::instance();
                  if (layouts.value(QStringLiteral("layouts/abc/window/state")).toByteArray() !=
                      QByteArray("\x01\x02"))
                      return std::string("the old state is not read");
                  if (layouts.keysUnder(QStringLiteral("layouts/abc/plots")) !=
                      QStringList{QStringLiteral("1/series"), QStringLiteral("size")})
                      return std::string("the old plots are not read");
                  if (layouts.contains(QStringLiteral("recentFiles")))
                      return std::string("not a layout, read as one");
                  layouts.setValue(QStringLiteral("layouts/abc/added"), 7);
                  if (layouts.value(QStringLiteral("layouts/abc/added")).toInt() != 7)
                      return std::string("a value set is not read back");
                  layouts.remove(QStringLiteral("layouts/abc/plots"));
                  layouts.waitForWrites();
                  return QFileInfo(layouts.fileName()).fileName().toStdString();
              }),
              "layouts.ini");
    ASSERT_EQ(checkInChild([&] {
                  useSettingsIn(user);
                  QSettings file(gui::UserLayouts::instance().fileName(), QSettings::IniFormat);
                  return file.allKeys().join(QLatin1Char(' ')).toStdString() + " = " +
                         file.value(QStringLiteral("layouts/abc/added")).toString().toStdString();
              }),
              "layouts/abc/added layouts/abc/window/state = 7");
}

}  // namespace leme::testing
