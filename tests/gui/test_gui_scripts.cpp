// The script dock (issue 16): a scenario's Python model opens in the editor; Save writes the file
// and reloads it into the running simulation (journaled with the code's hash); a mistake is
// marked at its line and the code that ran goes on.

#include <QDockWidget>
#include <QFile>
#include <QPushButton>
#include <QTemporaryDir>

#include "accumulator_script.h"
#include "app/gui/scripts/script_editor.h"
#include "app/gui/scripts/scripts_panel.h"
#include "gui_test_support.h"

using namespace leme;
using namespace leme::gui;

namespace {

const char* kScenario = R"(model Acc : PythonModel
  Python_P_Script = "acc.py"
task T
  Acc.Step
schedule T period 0.1
)";

void write(const QString& path, const char* text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}

}  // namespace

class ScriptsTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // Mesa, if GL is found (gui_test_support.h)
    }

    void savingReloadsAndAMistakeIsMarkedAtItsLine() {
        QTemporaryDir folder;
        write(folder.filePath("acc.py"), testing::kAccumulatorScript);
        write(folder.filePath("scenario.leme"), kScenario);
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, folder.filePath("scenario.leme")));
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("ScriptsDock"));
        QVERIFY(dock);
        auto* panel = dock->findChild<scripts::ScriptsPanel*>();
        QVERIFY(panel);
        QTRY_COMPARE(panel->instance(), QStringLiteral("Acc"));
        QTRY_VERIFY(dock->isVisible());
        QCOMPARE(panel->editor()->toPlainText(), QString::fromUtf8(testing::kAccumulatorScript));
        auto* save = panel->findChild<QPushButton*>();  // the first: Save and reload
        QVERIFY(save);

        // Edited and saved: the new code runs (a total that grows by 10 a step, not 2).
        QString edited = QString::fromUtf8(testing::kAccumulatorScript);
        edited.replace(QStringLiteral("+= f.Acc_U_Rate"), QStringLiteral("+= 5 * f.Acc_U_Rate"));
        panel->editor()->setPlainText(edited);
        save->click();
        QTRY_COMPARE(testing::kernelValue(*window.worker(), "Acc.Python_Y_Reloads"),
                     QStringLiteral("1"));
        const double before = testing::kernelValue(*window.worker(), "Acc.Acc_Y_Total").toDouble();
        window.worker()->step();
        QTRY_COMPARE(testing::kernelValue(*window.worker(), "Acc.Acc_Y_Total").toDouble(),
                     before + 10.0);

        // A syntax error on line 7: marked there; the code that ran stays.
        edited.replace(QStringLiteral("+= 5 * f.Acc_U_Rate"), QStringLiteral("+= 5 *"));
        panel->editor()->setPlainText(edited);
        save->click();
        QTRY_COMPARE(panel->editor()->errorLine(), 7);
        QCOMPARE(testing::kernelValue(*window.worker(), "Acc.Python_Y_Reloads"),
                 QStringLiteral("1"));
    }

  private:
    QTemporaryDir settingsDir_;
};

QTEST_MAIN(ScriptsTest)
#include "test_gui_scripts.moc"
