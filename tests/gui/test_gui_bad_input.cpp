// Bad input, by hand (issue 21): every place of the workbench where a user types or drops
// something refuses bad input with a message and applies nothing. Each case feeds wrong types,
// out-of-range numbers, NaN and infinity, empty and over-long text, control characters and line
// breaks, unknown names and files of the wrong kind, then checks the message is shown where
// that place shows its errors and that the kernel's fields, forcing, journal, breakpoints and
// bindings are what they were before.

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QTcpServer>
#include <QTextBlock>
#include <QUndoStack>
#include <cmath>
#include <filesystem>
#include <limits>

#include "accumulator_script.h"
#include "app/gui/binding/binding_manager.h"
#include "app/gui/binding/field_binding.h"
#include "app/gui/binding/linkage_dialog.h"
#include "app/gui/breakpoints/breakpoints_dialog.h"
#include "app/gui/breakpoints/breakpoints_feature.h"
#include "app/gui/history/session_controller.h"
#include "app/gui/plots/plot_docks.h"
#include "app/gui/plots/plot_panel.h"
#include "app/gui/plots/plots_feature.h"
#include "app/gui/scheduler/scheduler_feature.h"
#include "app/gui/scheduler/scheduler_panel.h"
#include "app/gui/scripts/script_editor.h"
#include "app/gui/scripts/scripts_feature.h"
#include "app/gui/scripts/scripts_panel.h"
#include "app/gui/serial_obc/serial_obc_panel.h"
#include "app/gui/share/share_feature.h"
#include "app/gui/share/share_panel.h"
#include "app/gui/thermal/thermal_feature.h"
#include "app/gui/thermal/thermal_panel.h"
#include "app/gui/user_layouts.h"
#include "app/gui/views3d/views3d_feature.h"
#include "gui_test_support.h"
#include "kernel/breakpoint.h"
#include "models/hitl/obc_if.h"
#include "views/3d/attitude_view.h"
#include "views/console_panel.h"
#include "views/event_log_model.h"
#include "views/event_log_panel.h"
#include "views/model_tree_model.h"
#include "widgets/quaternion_widget.h"
#include "widgets/widget_factory.h"

using namespace leme;
using namespace leme::gui;

namespace {

// Everything a refused input must leave alone, as the simulation thread sees it.
struct KernelState {
    std::string values;  // every field's text and forcing
    std::size_t journal = 0;
    std::size_t breakpoints = 0;
    bool operator==(const KernelState&) const = default;
};

KernelState kernelState(SimulationWorker& worker) {
    auto state = std::make_shared<KernelState>();
    bool answered = false;
    worker.runTask(
        [state](Simulator& sim) {
            for (const Field* f : sim.fields()) {
                state->values += f->path() + "=" + f->valueText() + (f->anyForced() ? "!" : "");
                state->values += '\n';
            }
            state->journal = sim.journal().size();
            state->breakpoints = sim.breakpoints().all().size();
            return Result::success();
        },
        [&answered](const Result&) { answered = true; });
    if (!QTest::qWaitFor([&answered] { return answered; }, 5000)) state->values = "!no answer";
    return *state;
}

// Texts that no field takes.
const QString kOverLong(5000, QLatin1Char('9'));
const QString kControl = QStringLiteral("1\x01");
const QString kTwoLines = QStringLiteral("1\n2");

void copyTree(const QString& from, const QString& to) {
    std::filesystem::copy(from.toStdString(), to.toStdString(),
                          std::filesystem::copy_options::recursive);
}

void write(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

QString lastLine(const QPlainTextEdit* text) { return text->document()->lastBlock().text(); }

QByteArray read(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray("!missing");
}

// Types `text` over a spin box's contents and presses Return.
void typeInto(QAbstractSpinBox* box, const QString& text) {
    box->setFocus();
    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

// Two Python models, each with its own script, for the script dock.
const char* kScriptScenario = R"(model Acc : PythonModel
  Python_P_Script = "acc.py"
model Other : PythonModel
  Python_P_Script = "other.py"
task T
  Acc.Step
  Other.Step
schedule T period 0.1
)";

// Applies commands at once, as the worker does between instants (the serial panel's sender).
class DirectSender : public views::CommandSender {
  public:
    explicit DirectSender(Simulator& sim) : sim_(sim) {}
    void send(const SteeringCommand& command, Answer answer) override {
        ++sent;
        answer(sim_.execute(command));
    }
    int sent = 0;

  private:
    Simulator& sim_;
};

// The PNG signature and the start of its IHDR chunk: 18 bytes, the literal's size less its
// terminating zero (a size of 20 read past the literal: a global-buffer-overflow, found by
// AddressSanitizer).
QByteArray pngStart() {
    static constexpr char bytes[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR\xff\xfe";
    return QByteArray(bytes, sizeof bytes - 1);
}

}  // namespace

class BadInputTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        QVERIFY(work_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // the 3D docks use Mesa (gui_test_support.h)
        // A copy of the testing scenario (it includes ../common), to spoil its workbench.ini.
        copyTree(testing::scenarioPath("testing"), dir("testing"));
        copyTree(testing::scenarioPath("common"), dir("common"));
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, dir("testing")));
        before_ = kernelState(*window_->worker());
        QVERIFY(before_.journal == 0 && before_.values.size() > 100);
    }

    // After every case: nothing of it reached the kernel, and no undo entry was made.
    void cleanup() {
        QCOMPARE(kernelState(*window_->worker()), before_);
        QCOMPARE(window_->undoStack()->count(), 0);
    }

    void cleanupTestCase() { window_.reset(); }

    void modelTreeRefusesBadValues() {
        views::ModelTreeModel* tree = window_->treeModel();
        QSignalSpy answers(tree, &views::ModelTreeModel::steeringAnswered);
        const std::vector<std::pair<QString, QString>> cases = {
            {"Spring.Osc_P_Mass", "abc"},
            {"Spring.Osc_P_Mass", "nan"},
            {"Spring.Osc_P_Mass", "inf"},
            {"Spring.Osc_P_Mass", "-inf"},
            {"Spring.Osc_P_Mass", ""},
            {"Spring.Osc_P_Mass", "   "},
            {"Spring.Osc_P_Mass", "1e999"},
            {"Spring.Osc_P_Mass", "-1"},  // below its minimum
            {"Spring.Osc_P_Mass", "1 2"},
            {"Spring.Osc_P_Mass", "[1,2]"},
            {"Spring.Osc_P_Mass", "\"text\""},
            {"Spring.Osc_P_Mass", kTwoLines},
            {"Spring.Osc_P_Mass", kControl},
            {"Spring.Osc_P_Mass", "1" + kOverLong},
            {"Ticks.Cnt_P_Increment", "1.5"},
            {"Ticks.Cnt_P_Increment", "-1"},
            {"Ticks.Cnt_P_Increment", "2000000"},
            {"Ticks.Cnt_P_Increment", "99999999999999999999999"},
            {"Ticks.Cnt_P_Mode", "Sideways"},
            {"Ticks.Cnt_P_Mode", "7"},
            {"Ticks.Cnt_P_Weights[0]", "11"},
            {"Ticks.Cnt_P_Weights[0]", "nan"},
            {"Body.Spin_P_Rate_B", "[1,2]"},
            {"Body.Spin_P_Rate_B", "[1,2,3,4]"},
            {"Body.Spin_P_Rate_B", "[1,nan,3]"},
            {"Body.Spin_P_Rate_B", "[1,2,abc]"},
            {"Body.Spin_P_Rate_B", "[1,2,300]"},  // one element above its maximum
            {"Body.Spin_P_Rate_B", "[1,2,3"},
            {"Body.Spin_P_Rate_B[1]", "[1,2,3]"},
            {"Ticks.Cnt_Y_Even", "maybe"},
        };
        for (const auto& [path, text] : cases) {
            const QModelIndex row = tree->indexOfPath(path);
            QVERIFY2(row.isValid(), qPrintable(path));
            const qsizetype seen = answers.count();
            window_->statusBar()->clearMessage();
            tree->setData(row.siblingAtColumn(views::ModelTreeModel::ValueColumn), text);
            QTRY_COMPARE(answers.count(), seen + 1);
            const QString what = path + QStringLiteral(" <- ") + text.left(40);
            QVERIFY2(!answers.back().at(1).toBool(), qPrintable(what));
            QVERIFY2(!tree->refusalOf(row).isEmpty(), qPrintable(what));  // the row, in red
            QVERIFY2(
                window_->statusBar()->currentMessage().startsWith(QStringLiteral("Refused")),
                qPrintable(what + QStringLiteral(": ") + window_->statusBar()->currentMessage()));
        }
    }

    void consoleRefusesBadLines() {
        views::ConsolePanel* console = window_->console();
        const QStringList lines = {
            "frobnicate Spring.Osc_P_Mass 2",
            "set",
            "set Spring.Osc_P_Mass",
            "set Spring.Osc_P_Mass abc",
            "set Spring.Osc_P_Mass nan",
            "set Spring.Osc_P_Mass inf",
            "set Spring.Osc_P_Mass -3",
            "set Spring.Osc_P_Mass 2 3",
            "set Spring.Osc_P_Mass 2\nset Spring.Osc_P_Mass 3",
            "set Spring.Osc_P_Mass \x01",
            "set Spring.Osc_P_Mass 1" + kOverLong,
            "set Nope.Nope 1",
            "set Spring.Osc_P_Nope 1",
            "set Spring.Osc_P_Mass[3] 1",
            "force Ticks.Cnt_P_Mode Sideways",
            "force Body.Spin_P_Rate_B [1,2]",
            "unforce Spring.Osc_P_Nope",
            "trigger Spring.Nope",
            "trigger Spring.Osc_P_Mass",
            "link Nope.X -> Spring.Osc_U_Force",
            "link Spring.Osc_Y_Position Spring.Osc_U_Force",
            "link Body.Spin_P_Rate_B -> Spring.Osc_U_Force",
            "unlink Nope.Nope",
            "reschedule Dynamics -1",
            "reschedule Dynamics abc",
            "reschedule Dynamics nan",
            "reschedule Nope 1",
            "\x07",
            kOverLong,
        };
        for (const QString& line : lines) {
            console->execute(line);
            const QString what = line.left(60);
            QTRY_VERIFY2(lastLine(console->output()).startsWith(QStringLiteral("error: ")) ||
                             lastLine(console->output()).startsWith(QStringLiteral("refused: ")),
                         qPrintable(what + QStringLiteral(": ") + lastLine(console->output())));
        }
    }

    void schedulerRefusesBadPeriods() {
        auto* panel = window_->feature<scheduler::SchedulerFeature>()->panel();
        for (const QString& period :
             {QStringLiteral("abc"), QStringLiteral("-1"), QStringLiteral("nan"),
              QStringLiteral("inf"), QStringLiteral(""), QStringLiteral("1 2 3"), kTwoLines,
              kOverLong}) {
            panel->reschedule(QStringLiteral("Dynamics"), period);
            QTRY_VERIFY2(panel->message().contains(QStringLiteral("Dynamics")),
                         qPrintable(period.left(20)));
        }
        panel->reschedule(QStringLiteral("NoSuchTask"), QStringLiteral("1"));
        QTRY_VERIFY(panel->message().contains(QStringLiteral("NoSuchTask")));
    }

    void breakpointsRefuseBadRules() {
        breakpoints::BreakpointsDialog* dialog =
            window_->feature<breakpoints::BreakpointsFeature>()->dialog();
        auto* message = dialog->findChild<QLabel*>(QStringLiteral("BreakpointsMessage"));
        QVERIFY(message);
        for (const QString& rules :
             {QStringLiteral(""), QStringLiteral(" ; ;"), QStringLiteral("Spring.Osc_P_Mass >"),
              QStringLiteral("Spring.Osc_P_Mass > abc"), QStringLiteral("Spring.Osc_P_Mass ?? 1"),
              QStringLiteral("Nope.Nope > 1"), QStringLiteral("Spring.Nope runs"),
              QStringLiteral("Spring.Osc_P_Mass > 1; Nope.Nope changes"),
              QStringLiteral("Spring.Osc_P_Mass > 1\n2"), kOverLong}) {
            message->clear();
            dialog->addBreakpoint(QStringLiteral("bad"), rules, true);
            QTRY_VERIFY2(!message->text().isEmpty(), qPrintable(rules.left(40)));
            QVERIFY2(!message->text().contains(QStringLiteral("added")),
                     qPrintable(message->text()));
        }
    }

    void bindingsRefuseBadSpecs() {
        binding::BindingManager* bindings = window_->bindings();
        const std::size_t bound = bindings->bindings().size();
        const int docks = int(window_->findChildren<QDockWidget*>().size());
        auto spec = [](const char* field, const char* widget) {
            binding::BindingSpec s;
            s.fieldPath = QString::fromLatin1(field);
            s.widgetType = QString::fromLatin1(widget);
            return s;
        };
        std::vector<binding::BindingSpec> cases = {
            spec("Nope.Nope", "Knob"), spec("Spring.Osc_P_Mass", "NoSuchWidget"),
            spec("", "Knob"),          spec("Body.Spin_P_Rate_B", "Knob"),
            spec("Spring", "Knob"),    spec("Spring.Osc_P_Mass\n", "Knob"),
        };
        for (double scale : {0.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
            binding::BindingSpec s = spec("Spring.Osc_P_Mass", "Knob");
            s.useAdapter = true;
            s.scale = scale;
            cases.push_back(s);
        }
        binding::BindingSpec limits = spec("Spring.Osc_P_Mass", "Knob");
        limits.useAdapter = true;
        limits.min = 5.0;
        limits.max = 1.0;
        cases.push_back(limits);
        binding::BindingSpec trigger = spec("Spring.Osc_P_Mass", "Knob");
        trigger.useAdapter = true;
        trigger.trigger = QStringLiteral("Spring.NoSuchEntry");
        cases.push_back(trigger);
        for (const binding::BindingSpec& s : cases) {
            QString reason;
            QVERIFY2(!bindings->bind(s, &reason), qPrintable(s.fieldPath + " " + s.widgetType));
            QVERIFY2(!reason.isEmpty(), qPrintable(s.fieldPath + " " + s.widgetType));
        }
        QCOMPARE(bindings->bindings().size(), bound);
        QCOMPARE(int(window_->findChildren<QDockWidget*>().size()), docks);

        // The linkage dialog: a search that finds nothing leaves nothing to accept.
        binding::LinkageDialog dialog(*window_->worker()->simulator(), bindings->factory(),
                                      window_.get());
        dialog.setFilter(QStringLiteral("no such field \n\x01"));
        QCOMPARE(dialog.fieldList()->count(), 0);
        QVERIFY(!dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled());
    }

    void widgetFieldsRefuseText() {
        // Every widget type's number boxes: text that is no number never becomes a value.
        const widgets::WidgetFactory& factory = window_->bindings()->factory();
        for (const QString& type : factory.typeNames()) {
            std::unique_ptr<QWidget> widget(factory.create(type));
            QVERIFY2(widget, qPrintable(type));
            widget->show();
            QSignalSpy changes(widget.get(), SIGNAL(steeringValueChanged(QList<double>)));
            QVERIFY2(changes.isValid(), qPrintable(type));
            for (QDoubleSpinBox* box : widget->findChildren<QDoubleSpinBox*>()) {
                const double value = box->value();
                for (const char* junk : {"abc", "nan", "inf", "--", ",,", "e", " "}) {
                    box->setFocus();
                    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
                    QTest::keyClicks(box, QLatin1String(junk));
                    QTest::keyClick(box, Qt::Key_Return);
                    QCOMPARE(box->value(), value);
                }
            }
            QVERIFY2(changes.isEmpty(), qPrintable(type));
        }

        // Four zeros typed in a quaternion's fields are no attitude: refused, shown back.
        widgets::QuaternionWidget quaternion;
        quaternion.setValue({1.0, 0.0, 0.0, 0.0});
        QSignalSpy changes(&quaternion, &widgets::QuaternionWidget::valueChanged);
        quaternion.findChild<QDoubleSpinBox*>(QStringLiteral("x"))->setValue(0.0);
        QCOMPARE(changes.count(), 0);
        QCOMPARE(quaternion.value(), (widgets::Quat{1.0, 0.0, 0.0, 0.0}));
        QCOMPARE(quaternion.findChild<QDoubleSpinBox*>(QStringLiteral("x"))->value(), 1.0);
    }

    void serialPanelSendsNothingOfABadPort() {
        Simulator sim;
        sim.addModel(std::make_unique<models::ObcIF>("ObcIF"));
        sim.configure();
        sim.connect();
        sim.initialise();
        DirectSender sender(sim);
        views::FrameLayout layout(sim.fields());
        serial_obc::SerialObcPanel panel(&sender);
        panel.setFrameLayout(&layout);
        auto* port = panel.findChild<QComboBox*>(QStringLiteral("port"));
        auto* answer = panel.findChild<QLabel*>(QStringLiteral("answer"));
        const std::string device = sim.findField("ObcIF.ObcIF_P_Device")->valueText();
        const std::string connected = sim.findField("ObcIF.ObcIF_P_Connect")->valueText();
        // A control character does not read as a value: nothing is sent.
        port->setCurrentText(QStringLiteral("/dev/tty\x01S0"));
        panel.findChild<QPushButton*>(QStringLiteral("connect"))->click();
        QCOMPARE(sender.sent, 0);
        QVERIFY(answer->text().startsWith(QStringLiteral("refused")));
        // Too long for the field: the kernel refuses it and the rest is not sent.
        port->setCurrentText(QStringLiteral("/dev/") + kOverLong);
        panel.findChild<QPushButton*>(QStringLiteral("connect"))->click();
        QCOMPARE(sender.sent, 1);
        QVERIFY(answer->text().startsWith(QStringLiteral("refused")));
        QCOMPARE(QString::fromStdString(sim.findField("ObcIF.ObcIF_P_Device")->valueText()),
                 QString::fromStdString(device));
        QCOMPARE(QString::fromStdString(sim.findField("ObcIF.ObcIF_P_Connect")->valueText()),
                 QString::fromStdString(connected));
        QVERIFY(sim.journal().empty());
    }

    void sessionsRefuseBadTitlesAndFolders() {
        SessionController* sessions = window_->sessions();
        QSignalSpy failed(sessions, &SessionController::failed);
        QSignalSpy opened(sessions, &SessionController::opened);
        // A title is one line of tree.txt.
        sessions->record(dir("session-bad"), QStringLiteral("two\nlines"));
        QCOMPARE(failed.count(), 1);
        QCOMPARE(sessions->mode(), SessionController::Mode::Closed);
        QVERIFY(!QFileInfo::exists(dir("session-bad")));

        // A folder that is not a session, and one whose session.txt is garbage.
        QDir().mkpath(dir("not-a-session"));
        sessions->open(dir("not-a-session"));
        QDir().mkpath(dir("garbage-session"));
        write(dir("garbage-session/session.txt"), QByteArray("\x89PNG\r\n\x1a\n\0\0garbage", 16));
        write(dir("garbage-session/tree.txt"), "0\tnot\ta\ttree\n\n\x01\x02");
        sessions->open(dir("garbage-session"));
        QTRY_COMPARE(opened.count(), 2);
        for (const QList<QVariant>& answer : opened) {
            QVERIFY(!answer.at(0).toBool());
            QVERIFY(!answer.at(1).toString().isEmpty());
        }
        QVERIFY(window_->statusBar()->currentMessage().startsWith(
            QStringLiteral("Could not open the session")));
        QVERIFY(window_->worker()->isReady());
        QCOMPARE(sessions->mode(), SessionController::Mode::Closed);
    }

    void filesOfTheWrongKindAreRefused() {
        SimulationWorker& worker = *window_->worker();
        const QString scenario = worker.scenario();
        write(dir("picture.png"), pngStart());
        write(dir("notes.txt"), "this is not a snapshot\n");
        write(dir("garbage.journal"),
              "# time command path value\n0 set Spring.Osc_P_Mass 2\nabc\x01\n"
              "1 set Nope.Nope 1\n2 set Spring.Osc_P_Mass nan\n");
        write(dir("empty.journal"), "");
        QDir().mkpath(dir("empty-folder"));
        QDir().mkpath(dir("not-a-session"));

        // Open scenario on a picture, an empty folder, a missing path, a folder that is not a
        // session: refused before anything closes; the open scenario stays as it was.
        for (const QString& path :
             {dir("picture.png"), dir("empty-folder"), dir("no-such-thing"), dir("notes.txt")}) {
            QSignalSpy loaded(window_.get(), &MainWindow::scenarioLoaded);
            window_->statusBar()->clearMessage();
            window_->openPath(path);
            QTRY_COMPARE(loaded.count(), 1);
            QVERIFY(!loaded.front().front().toBool());
            QVERIFY2(
                window_->statusBar()->currentMessage().startsWith(QStringLiteral("Could not load")),
                qPrintable(window_->statusBar()->currentMessage()));
            QVERIFY(worker.isReady());
            QCOMPARE(worker.scenario(), scenario);
        }
        window_->openPath(dir("not-a-session"));
        QTRY_VERIFY(
            window_->statusBar()->currentMessage().startsWith(QStringLiteral("Could not load")));

        // A snapshot restored from a text file, a picture and a missing file.
        for (const QString& path : {dir("notes.txt"), dir("picture.png"), dir("missing.lsnap")}) {
            window_->statusBar()->clearMessage();
            window_->restoreSnapshot(path);
            QTRY_VERIFY2(!window_->statusBar()->currentMessage().isEmpty(), qPrintable(path));
            QVERIFY(!window_->statusBar()->currentMessage().startsWith(
                QStringLiteral("Snapshot restored")));
        }

        // A journal with garbage in it: nothing of it is scheduled, not even its good first line.
        window_->statusBar()->clearMessage();
        window_->replayJournal(dir("garbage.journal"));
        QTRY_VERIFY(
            window_->statusBar()->currentMessage().startsWith(QStringLiteral("The journal")));
        QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("not scheduled")));
        window_->replayJournal(dir("picture.png"));
        QTRY_VERIFY(window_->statusBar()->currentMessage().contains(dir("picture.png")));
        QCOMPARE(kernelState(worker), before_);
        worker.runUntil(secondsToNanoseconds(0.5));  // a scheduled entry would apply on the way
        QTRY_VERIFY(worker.frame().simulationTime >= secondsToNanoseconds(0.5) &&
                    worker.state() != SimulatorState::Executing);
        before_ = kernelState(worker);  // the run moved time, and nothing else
        QCOMPARE(before_.journal, std::size_t(0));
    }

    void malformedWorkbenchIniIsReported() {
        // Unknown docks and fields, numbers that are not numbers, lines that are not settings.
        write(dir("testing/workbench.ini"),
              "[arrangement]\nright=NoSuchDock, ConsoleDock\nrightShare=abc\nbottomShare=nan\n"
              "tabbed=>>\n"
              "[bindings]\nlist/size=3\nlist/1/field=Nope.Nope\nlist/1/widget=Knob\n"
              "list/2/field=Spring.Osc_P_Mass\nlist/2/widget=Knob\nlist/2/adapter=true\n"
              "list/2/scale=abc\nlist/3/field=Spring.Osc_P_Mass\nlist/3/widget=Toaster\n"
              "[plots]\nlist/size=1\nlist/1/fields=Nope.X, Spring.Osc_Y_Position, Spring[\n"
              "[junk\nthis line is no setting\n\x01\x02\n");
        gui::UserLayouts::instance().remove(QStringLiteral("layouts"));
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, dir("testing")));
        QCOMPARE(window.bindings()->bindings().size(), std::size_t(0));
        QStringList warnings;
        const views::EventLogModel* log = window.logPanel()->model();
        for (int i = 0; i < log->rowCount(); ++i) {
            if (log->entry(i).source == "Workbench")
                warnings << QString::fromStdString(log->entry(i).message);
        }
        const QString all = warnings.join(QLatin1Char('\n'));
        for (const char* expected : {"NoSuchDock", "rightShare=abc", "bottomShare=nan", "Nope.Nope",
                                     "Toaster", "Nope.X", "Spring["}) {
            QVERIFY2(all.contains(QLatin1String(expected)), qPrintable(expected + ("\n" + all)));
        }
        QVERIFY2(all.contains(QStringLiteral("scale")), qPrintable(all));
        QFile::remove(dir("testing/workbench.ini"));
    }

    void bodyMeshOfTheWrongKindIsRefused() {
        views::AttitudeView* view = window_->feature<views3d::Views3DFeature>()->attitudeView();
        QVERIFY2(view, "no OpenGL: run under xvfb-run (tests/gui/gui.cmake)");
        write(dir("mesh.obj"), "this is not a mesh\n\x01\x02\n");
        write(dir("empty.gltf"), "");
        for (const QString& path :
             {dir("mesh.obj"), dir("empty.gltf"), dir("picture.png"), dir("no-such-mesh.stl")}) {
            QSignalSpy loaded(view, &views::AttitudeView::bodyMeshLoaded);
            view->loadBodyMesh(path, 1.0f, {});
            QTRY_COMPARE(loaded.count(), 1);
            QVERIFY(!loaded.front().front().toBool());
            QVERIFY2(view->statusLabel()->text().contains(QFileInfo(path).fileName()),
                     qPrintable(view->statusLabel()->text()));
            QVERIFY(!view->showsBodyMesh());
        }
    }

    // The script dock: code that does not load is refused by the kernel with the reason (and
    // its line); the code that ran goes on, no reload is counted and none is journaled. A script
    // file that is missing or not text is not opened, so Save cannot write another script's text
    // (or this one's bytes, mangled) over it.
    void scriptsPanelRefusesBadCodeAndFiles() {
#ifndef LEME_WITH_PYTHON
        QSKIP("built without Python (LEME_WITH_PYTHON=OFF)");
#else
        QDir().mkpath(dir("scripts"));
        write(dir("scripts/acc.py"), testing::kAccumulatorScript);
        write(dir("scripts/other.py"), testing::kAccumulatorScript);
        write(dir("scripts/scenario.leme"), kScriptScenario);
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, dir("scripts/scenario.leme")));
        auto* panel = window.feature<scripts::ScriptsFeature>()->panel();
        QTRY_COMPARE(panel->instance(), QStringLiteral("Acc"));
        auto* save = panel->findChild<QPushButton*>();  // the first: Save and reload
        auto* chooser = panel->findChild<QComboBox*>();
        auto* status = panel->findChildren<QLabel*>().back();
        QVERIFY(save && chooser && status);
        const KernelState before = kernelState(*window.worker());

        const std::vector<std::pair<QString, const char*>> bad = {
            {QString(), "FIELDS"},
            {kOverLong, "SyntaxError"},
            {QStringLiteral("FIELDS = 5\nENTRY_POINTS = {}\n"), "FIELDS"},
            {QStringLiteral("raise RuntimeError('not today')\n"), "not today"},
            {QString::fromUtf8(testing::kAccumulatorScript) + QStringLiteral("\x01\n"), "acc.py"},
            // Other fields than the running code's: fixed while the scenario runs.
            {QString::fromUtf8(testing::kAccumulatorScript)
                 .replace(QStringLiteral("Acc_U_Rate"), QStringLiteral("Acc_U_Speed")),
             "other fields"},
            {QStringLiteral("def step(f):\n    f.Acc_Y_Total +=\n"), "SyntaxError"},
        };
        for (const auto& [code, reason] : bad) {
            panel->editor()->setPlainText(code);
            status->clear();
            save->click();
            QTRY_VERIFY2(!status->text().isEmpty() && status->text() != panel->file(),
                         qPrintable(code.left(40)));
            QVERIFY2(status->text().contains(QLatin1String(reason)),
                     qPrintable(code.left(40) + QStringLiteral(": ") + status->text()));
            QCOMPARE(kernelState(*window.worker()), before);
        }
        // The last mistake is marked at its line.
        QCOMPARE(panel->editor()->errorLine(), 2);

        // Other's script is gone from the disk: not opened, and Save writes nothing.
        QVERIFY(QFile::remove(dir("scripts/other.py")));
        chooser->setCurrentIndex(1);
        QCOMPARE(panel->instance(), QStringLiteral("Other"));
        QVERIFY2(status->text().contains(QStringLiteral("Cannot read")) &&
                     status->text().contains(QStringLiteral("other.py")),
                 qPrintable(status->text()));
        QVERIFY(panel->editor()->toPlainText().isEmpty());
        QVERIFY(!save->isEnabled());
        QVERIFY(!panel->save());
        QVERIFY(!QFileInfo::exists(dir("scripts/other.py")));
        // Reload asks the kernel, which says it cannot read the script.
        panel->findChildren<QPushButton*>().at(1)->click();
        QTRY_VERIFY2(status->text().contains(QStringLiteral("cannot read")),
                     qPrintable(status->text()));
        QCOMPARE(kernelState(*window.worker()), before);

        // A picture where the script was: not opened as text, its bytes stay as they were.
        const QByteArray picture = pngStart();
        write(dir("scripts/other.py"), picture);
        chooser->setCurrentIndex(0);
        chooser->setCurrentIndex(1);
        QVERIFY2(status->text().contains(QStringLiteral("not UTF-8 text")),
                 qPrintable(status->text()));
        QVERIFY(!panel->save());
        QCOMPARE(read(dir("scripts/other.py")), picture);
        panel->findChildren<QPushButton*>().at(1)->click();
        QTRY_VERIFY2(status->text().contains(QStringLiteral("other.py")),
                     qPrintable(status->text()));
        QCOMPARE(kernelState(*window.worker()), before);
        QCOMPARE(testing::kernelValue(*window.worker(), "Acc.Python_Y_Reloads"),
                 QStringLiteral("0"));
        QCOMPARE(testing::kernelValue(*window.worker(), "Other.Python_Y_Reloads"),
                 QStringLiteral("0"));
#endif
    }

    // The share dock: a port that is no port is never taken; a port that is taken is said so,
    // and nothing is shared.
    void sharePanelRefusesBadPorts() {
        auto* feature = window_->feature<share::ShareFeature>();
        share::SharePanel* panel = feature->panel();
        auto* port = panel->findChild<QSpinBox*>(QStringLiteral("sharePort"));
        auto* status = panel->findChild<QLabel*>(QStringLiteral("shareStatus"));
        auto* startStop = panel->findChild<QPushButton*>(QStringLiteral("shareStartStop"));
        auto* token = panel->findChild<QLineEdit*>(QStringLiteral("shareToken"));
        QVERIFY(port && status && startStop && token);
        const int value = port->value();
        // Characters that are no digit are not taken (the box shows what it holds).
        for (const QString& junk :
             {QStringLiteral("abc"), QStringLiteral("nan"), QStringLiteral("--"),
              QStringLiteral(" "), QStringLiteral("#"), QStringLiteral("+,")}) {
            typeInto(port, junk);
            QVERIFY2(port->value() == value,
                     qPrintable(junk + QStringLiteral(" -> ") + QString::number(port->value())));
        }
        typeInto(port, QStringLiteral("70000"));
        QVERIFY2(port->value() <= 65535, qPrintable(QString::number(port->value())));
        port->setValue(value);
        // The token and the addresses are to be read, not typed into.
        QTest::keyClicks(token, QStringLiteral("guess"));
        QVERIFY(token->text().isEmpty());

        // A port another program listens on.
        QTcpServer other;
        QVERIFY(other.listen(QHostAddress::LocalHost, 0));
        port->setValue(other.serverPort());
        startStop->click();
        QVERIFY(!feature->server());
        QVERIFY2(status->text().startsWith(QStringLiteral("Not shared")) &&
                     status->text().contains(QString::number(other.serverPort())),
                 qPrintable(status->text()));
        QCOMPARE(startStop->text(), QStringLiteral("Start sharing"));
        QVERIFY(panel->findChild<QLineEdit*>(QStringLiteral("shareAddress"))->text().isEmpty());
        QVERIFY(port->isEnabled());
        port->setValue(value);

        // No scenario open: nothing to share.
        MainWindow empty;
        auto* emptyFeature = empty.feature<share::ShareFeature>();
        emptyFeature->panel()->findChild<QPushButton*>(QStringLiteral("shareStartStop"))->click();
        QVERIFY(!emptyFeature->server());
        QCOMPARE(emptyFeature->panel()->findChild<QLabel*>(QStringLiteral("shareStatus"))->text(),
                 QStringLiteral("Open a scenario first."));
    }

    // The thermal panel takes clicks only: one that is not on a node of a strip (the names, a
    // one-node disc, the colour scale, the heaters, a strip before its first frame) plots
    // nothing, and a node clicked again is not plotted twice. Off a node there is nothing to
    // refuse, so nothing is said: the panel's tooltip says where to click.
    void thermalPanelPlotsOnlyNodes() {
        MainWindow window;
        window.show();
        QVERIFY(testing::openAndWait(window, testing::scenarioPath("thermal")));
        auto* feature = window.feature<thermal::ThermalFeature>();
        thermal::ThermalPanel* panel = feature->panel();
        QTRY_VERIFY(feature->dock()->isVisible());
        feature->dock()->raise();
        window.worker()->step();
        QTRY_VERIFY(!panel->networks().empty() && !panel->networks().front().kelvin.empty());
        std::size_t bar = 0, tank = 0;
        for (std::size_t i = 0; i < panel->networks().size(); ++i) {
            if (panel->networks()[i].kelvin.size() > 1) bar = i;
            if (panel->networks()[i].kelvin.size() == 1) tank = i;
        }
        // Rows as the panel lays them out: 8 px margin, 44 px strips, a 14 px scale under each.
        auto rowY = [](std::size_t row) { return 8 + int(row) * 66 + 22; };
        const int stripX = panel->width() - 20;
        QVERIFY(!panel->nodeAt(QPoint(stripX, rowY(bar))).isEmpty());
        QSignalSpy plotted(panel, &thermal::ThermalPanel::plotRequested);
        plots::PlotPanel* plot = window.feature<plots::PlotsFeature>()->docks()->current();
        const int series = plot->seriesCount();
        for (const QPoint& off :
             {QPoint(20, rowY(bar)), QPoint(170, rowY(tank)), QPoint(stripX, rowY(bar) + 30),
              QPoint(20, panel->height() - 5), QPoint(-5, -5)}) {
            QTest::mouseClick(panel, Qt::LeftButton, {}, off);
            QCOMPARE(plotted.count(), 0);
        }
        panel->setFrameLayout(&window.worker()->layout());  // as a scenario just opened
        QTest::mouseClick(panel, Qt::LeftButton, {}, QPoint(stripX, rowY(bar)));
        QCOMPARE(plotted.count(), 0);
        QCOMPARE(plot->seriesCount(), series);
        window.worker()->step();
        QTRY_VERIFY(!panel->networks()[bar].kelvin.empty());
        QTest::mouseClick(panel, Qt::LeftButton, {}, QPoint(stripX, rowY(bar)));
        QTest::mouseClick(panel, Qt::LeftButton, {}, QPoint(stripX, rowY(bar)));
        QCOMPARE(plotted.count(), 2);
        QTRY_COMPARE(plot->seriesCount(), series + 1);
        QCOMPARE(window.undoStack()->count(), 0);
    }

  private:
    QString dir(const char* name) const { return QDir(work_.path()).filePath(QLatin1String(name)); }

    QTemporaryDir settingsDir_;
    QTemporaryDir work_;
    std::unique_ptr<MainWindow> window_;
    KernelState before_;
};

QTEST_MAIN(BadInputTest)
#include "test_gui_bad_input.moc"
