// The workbench end to end on the small testing scenario: open, run, hold, step; edit and force
// a field in the tree and see the kernel's value; a refused value shows its error and changes
// nothing; the console; undo; the event log; the layout kept per scenario and the scenario's
// default layout (workbench.ini); plots that show the past from the field history, several
// plots, drops from the tree, zoom.

#include <QAbstractSeries>
#include <QAction>
#include <QChart>
#include <QCompleter>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QImage>
#include <QLineEdit>
#include <QMimeData>
#include <QPaintEvent>
#include <QPlainTextEdit>
#include <QPointer>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "app/gui/binding/binding_manager.h"
#include "app/gui/breakpoints/breakpoints_feature.h"
#include "app/gui/field_history.h"
#include "app/gui/frame_fields.h"
#include "app/gui/layout_store.h"
#include "app/gui/plots/plot_chart_view.h"
#include "app/gui/plots/plot_docks.h"
#include "app/gui/plots/plot_panel.h"
#include "app/gui/plots/plots_feature.h"
#include "app/gui/scheduler/scheduler_feature.h"
#include "app/gui/simulation_status.h"
#include "app/gui/thermal/thermal_feature.h"
#include "app/gui/views3d/views3d_feature.h"
#include "gui_test_support.h"
#include "views/console_panel.h"
#include "views/event_log_model.h"
#include "views/event_log_panel.h"
#include "views/history_line_edit.h"
#include "views/model_tree_model.h"
#include "views/model_tree_panel.h"

using namespace leme;
using namespace leme::gui;
using leme::views::ModelTreeModel;

namespace {

// The rectangles a widget is asked to paint.
class PaintRecorder : public QObject {
  public:
    explicit PaintRecorder(QWidget* watched) { watched->installEventFilter(this); }
    QList<QRect> rects;

  protected:
    bool eventFilter(QObject* /*watched*/, QEvent* event) override {
        if (event->type() == QEvent::Paint) rects << static_cast<QPaintEvent*>(event)->rect();
        return false;
    }
};

}  // namespace

class WorkbenchTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        testing::useTemporarySettings(settingsDir_);
        testing::pinGlDriverForLeakReport();  // Mesa, if GL is found (gui_test_support.h)
    }

    void init() {
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("testing")));
    }

    void cleanup() { window_.reset(); }

    void opensTheTree() {
        ModelTreeModel* tree = window_->treeModel();
        QVERIFY(tree->rowCount() >= 5);
        const QModelIndex mass = tree->indexOfPath(QStringLiteral("Spring.Osc_P_Mass"));
        QVERIFY(mass.isValid());
        QCOMPARE(tree->data(mass.siblingAtColumn(ModelTreeModel::UnitColumn)).toString(),
                 QStringLiteral("kg"));
        QTRY_COMPARE(tree->valueTextOf(mass), QStringLiteral("1"));
        // Vectors expand to elements, each addressable.
        const QModelIndex rate = tree->indexOfPath(QStringLiteral("Body.Spin_P_Rate_B"));
        QCOMPARE(tree->rowCount(rate), 3);
        QCOMPARE(tree->pathOf(tree->index(2, 0, rate)), QStringLiteral("Body.Spin_P_Rate_B[2]"));
        // Composite children are nested under their parent.
        QVERIFY(tree->indexOfPath(QStringLiteral("Chain/G1")).isValid());
        QCOMPARE(tree->indexOfPath(QStringLiteral("Chain/G1")).parent(),
                 tree->indexOfPath(QStringLiteral("Chain")));
    }

    void runsHoldsAndSteps() {
        SimulationWorker* worker = window_->worker();
        window_->runHoldAction()->trigger();
        QTRY_COMPARE(worker->state(), SimulatorState::Executing);
        QTRY_VERIFY(worker->frame().simulationTime > secondsToNanoseconds(1.0));
        window_->runHoldAction()->trigger();
        QTRY_COMPARE(worker->state(), SimulatorState::Standby);
        QTest::qWait(100);
        const Nanoseconds held = worker->frame().simulationTime;
        QTest::qWait(200);
        QCOMPARE(worker->frame().simulationTime, held);
        window_->stepAction()->trigger();
        QTRY_VERIFY(worker->frame().simulationTime > held);
        QVERIFY(worker->frame().simulationTime <= held + secondsToNanoseconds(0.1));
        QTRY_COMPARE(worker->state(), SimulatorState::Standby);
        QVERIFY(window_->logPanel()->model()->rowCount() > 0);
    }

    void aRunIsPaintedAfterTheLoadWithoutLayingTheWindowOut() {
        // The load held the window's painting (MainWindow::holdPainting): the frames after it
        // are painted, the status readouts and the tree's values alike. A frame's new texts lay
        // out nothing: a window laid out at each frame cost more than painting it, and was what
        // hid a load that left nothing painted at all.
        testing::EventCounter timePaints(window_->status()->timeLabel(), QEvent::Paint);
        testing::EventCounter treePaints(window_->treePanel()->view()->viewport(), QEvent::Paint);
        testing::EventCounter layouts(window_.get(), QEvent::LayoutRequest);
        QSignalSpy treeRowsChanged(window_->treeModel(), &QAbstractItemModel::dataChanged);
        int frames = 0;
        connect(window_->worker(), &SimulationWorker::frameReady, this, [&frames] { ++frames; });
        window_->worker()->setSpeed(Speed{});
        window_->worker()->run();
        QTest::qWait(1500);
        window_->worker()->hold();
        QVERIFY(frames >= 20);  // 60 a second
        QVERIFY2(timePaints.count() >= frames / 4,
                 qPrintable(
                     QStringLiteral("%1 paints of %2 frames").arg(timePaints.count()).arg(frames)));
        QVERIFY2(treePaints.count() >= frames / 4,
                 qPrintable(
                     QStringLiteral("%1 paints of %2 frames").arg(treePaints.count()).arg(frames)));
        // A readout grows a few times (t = 9 s to 10 s...); the run and hold change the tool bar.
        QVERIFY2(
            layouts.count() <= frames / 4,
            qPrintable(QStringLiteral("%1 layouts in %2 frames").arg(layouts.count()).arg(frames)));
        QCOMPARE(treeRowsChanged.count(), 0);  // one repaint a frame (valuesChanged)
    }

    void aFrameRepaintsTheTreesValuesAndAForceItsRows() {
        // A frame changes the value column only: the other columns are not painted, nor their
        // text laid out, again. A force makes its row bold and coloured: the whole tree is.
        ModelTreeModel* tree = window_->treeModel();
        QTreeView* view = window_->treePanel()->view();
        const QHeaderView* header = view->header();
        const int left = header->sectionViewportPosition(ModelTreeModel::ValueColumn);
        const int right = left + header->sectionSize(ModelTreeModel::ValueColumn);
        QVERIFY(left > 0 && right < view->viewport()->width());  // other columns are on screen
        window_->worker()->setSpeed(Speed{});
        window_->worker()->run();
        QTest::qWait(300);  // the first frame paints everything
        PaintRecorder paints(view->viewport());
        QTest::qWait(1000);
        QVERIFY(paints.rects.size() >= 10);  // 60 frames a second
        for (const QRect& rect : paints.rects) {
            QVERIFY2(rect.left() >= left && rect.left() + rect.width() <= right,
                     qPrintable(QStringLiteral("painted x %1 to %2, the value column is %3 to %4")
                                    .arg(rect.left())
                                    .arg(rect.left() + rect.width())
                                    .arg(left)
                                    .arg(right)));
        }
        paints.rects.clear();
        const QModelIndex element = tree->indexOfPath(QStringLiteral("Body.Spin_P_Rate_B[2]"));
        tree->steer(element, SteeringAction::Force, QStringLiteral("0.5"));
        QTRY_VERIFY(tree->isForced(element));
        QTRY_VERIFY(std::any_of(paints.rects.begin(), paints.rects.end(), [&](const QRect& r) {
            return r.left() == 0 && r.width() == view->viewport()->width();
        }));
        window_->worker()->hold();

        // The tree's delegate draws the text it laid out once (views/cached_text_delegate.h)
        // in the row's colour: the forced field's name has pixels of the forced orange, the
        // name of the field above it none.
        const QModelIndex row =
            window_->treePanel()->viewIndexOfPath(QStringLiteral("Body.Spin_P_Rate_B"));
        const QModelIndex above = view->indexAbove(row);
        const QImage drawn = view->viewport()->grab().toImage();
        auto hasForcedOrange = [&](const QModelIndex& index) {
            const QRect cell = view->visualRect(index) & drawn.rect();
            for (int y = cell.top(); y <= cell.bottom(); ++y) {
                for (int x = cell.left(); x <= cell.right(); ++x) {
                    const QColor c = drawn.pixelColor(x, y);
                    if (std::abs(c.red() - 0xb0) < 16 && std::abs(c.green() - 0x50) < 16 &&
                        c.blue() < 16)
                        return true;
                }
            }
            return false;
        };
        QVERIFY(hasForcedOrange(row));
        QVERIFY(!hasForcedOrange(above));
    }

    void editsAndForcesInTheTree() {
        ModelTreeModel* tree = window_->treeModel();
        SimulationWorker* worker = window_->worker();
        const QModelIndex mass = tree->indexOfPath(QStringLiteral("Spring.Osc_P_Mass"));
        QVERIFY(
            tree->setData(mass.siblingAtColumn(ModelTreeModel::ValueColumn), QStringLiteral("4")));
        QTRY_COMPARE(tree->valueTextOf(mass), QStringLiteral("4"));
        QCOMPARE(testing::kernelValue(*worker, "Spring.Osc_P_Mass"), QStringLiteral("4"));

        const QModelIndex element = tree->indexOfPath(QStringLiteral("Body.Spin_P_Rate_B[2]"));
        tree->steer(element, SteeringAction::Force, QStringLiteral("0.5"));
        QTRY_VERIFY(tree->isForced(element));
        bool forced = false;
        QCOMPARE(testing::kernelValue(*worker, "Body.Spin_P_Rate_B", &forced),
                 QStringLiteral("[0,0,0.5]"));
        QVERIFY(forced);
        QVERIFY(
            tree->data(element.siblingAtColumn(ModelTreeModel::ForcedColumn)).toString().size() >
            0);
        QVERIFY(tree->data(element, Qt::FontRole).value<QFont>().bold());

        tree->steer(element, SteeringAction::Unforce);
        QTRY_VERIFY(!tree->isForced(element));
        QCOMPARE(testing::kernelValue(*worker, "Body.Spin_P_Rate_B", &forced),
                 QStringLiteral("[0,0,0.1]"));
        QVERIFY(!forced);

        // Undo sends the inverse command: the previous value comes back.
        QVERIFY(window_->undoStack()->canUndo());
        window_->undoStack()->undo();  // unforce -> force 0.5 again
        QTRY_VERIFY(tree->isForced(element));
    }

    void aRefusedValueShowsItsErrorAndChangesNothing() {
        ModelTreeModel* tree = window_->treeModel();
        SimulationWorker* worker = window_->worker();
        const QModelIndex mass = tree->indexOfPath(QStringLiteral("Spring.Osc_P_Mass"));
        QSignalSpy answered(tree, &ModelTreeModel::steeringAnswered);
        tree->setData(mass.siblingAtColumn(ModelTreeModel::ValueColumn), QStringLiteral("-1"));
        QTRY_COMPARE(answered.size(), 1);
        QCOMPARE(answered.front().at(1).toBool(), false);
        const QString refusal = tree->refusalOf(mass);
        qInfo() << "kernel refusal:" << refusal;
        QVERIFY(!refusal.isEmpty());
        QCOMPARE(tree->data(mass, Qt::ToolTipRole).toString(), refusal);
        QVERIFY(tree->data(mass, Qt::ForegroundRole).isValid());
        QCOMPARE(testing::kernelValue(*worker, "Spring.Osc_P_Mass"), QStringLiteral("1"));

        // Text that is not a value at all never reaches the kernel, and says why.
        tree->setData(mass.siblingAtColumn(ModelTreeModel::ValueColumn), QStringLiteral("[1,"));
        QTRY_COMPARE(answered.size(), 2);
        QVERIFY(!tree->refusalOf(mass).isEmpty());
        QCOMPARE(testing::kernelValue(*worker, "Spring.Osc_P_Mass"), QStringLiteral("1"));

        // A value the kernel accepts clears the refusal.
        tree->setData(mass.siblingAtColumn(ModelTreeModel::ValueColumn), QStringLiteral("2"));
        QTRY_VERIFY(tree->refusalOf(mass).isEmpty());
    }

    void consoleTakesJournalCommands() {
        views::ConsolePanel* console = window_->console();
        console->execute(QStringLiteral("force Sensor.Gain_P_Gain 3"));
        QTRY_VERIFY(console->output()->toPlainText().contains(QStringLiteral("ok")));
        bool forced = false;
        QCOMPARE(testing::kernelValue(*window_->worker(), "Sensor.Gain_P_Gain", &forced),
                 QStringLiteral("3"));
        QVERIFY(forced);
        console->execute(QStringLiteral("set Nowhere.Nothing 1"));
        QTRY_VERIFY(console->output()->toPlainText().contains(QStringLiteral("refused")));
        console->execute(QStringLiteral("unforce Sensor.Gain_P_Gain 3"));
        QTRY_VERIFY(console->output()->toPlainText().contains(QStringLiteral("takes no value")));
        // Paths complete after the command word.
        console->completer()->setCompletionPrefix(QStringLiteral("force Spring.Osc_P_M"));
        QCOMPARE(console->completer()->currentCompletion(),
                 QStringLiteral("force Spring.Osc_P_Mass"));
    }

    void filtersTheTreeByName() {
        views::ModelTreePanel* panel = window_->treePanel();
        panel->filterEdit()->setText(QStringLiteral("Osc_P_Mass"));
        QAbstractItemModel* shown = panel->view()->model();
        QCOMPARE(shown->rowCount(), 1);  // only Spring keeps a match
        QCOMPARE(shown->rowCount(shown->index(0, 0)), 1);
        panel->filterEdit()->clear();
        QVERIFY(shown->rowCount() >= 5);
    }

    void keepsTheLayoutPerScenario() {
        auto* console = window_->findChild<QDockWidget*>(QStringLiteral("ConsoleDock"));
        QVERIFY(console);
        console->hide();
        window_->close();  // saves the layout of this scenario
        QVERIFY(consoleHiddenInANewWindow());
    }

    // A load restores its layout on later turns of the event loop (MainWindow::runLoadSteps).
    // Closed in between, the window must not save what it still shows, the layout of the
    // scenario before, over the one it was loading.
    void aLayoutIsNotSavedBeforeItIsRestored() {
        auto* console = window_->findChild<QDockWidget*>(QStringLiteral("ConsoleDock"));
        QVERIFY(console);
        console->hide();  // "testing" keeps its console hidden
        // A copy elsewhere is another scenario, with a layout of its own: the console shown.
        QTemporaryDir copies;
        QVERIFY(QDir(copies.path()).mkpath(QStringLiteral("testing")) &&
                QDir(copies.path()).mkpath(QStringLiteral("common")));
        for (const char* file : {"testing/scenario.leme", "common/time.leme"}) {
            QVERIFY(QFile::copy(testing::scenarioPath(file), copies.filePath(QLatin1String(file))));
        }
        QVERIFY(testing::openAndWait(*window_, copies.filePath(QStringLiteral("testing"))));
        console->show();

        bool closed = false;
        connect(window_->worker(), &SimulationWorker::loaded, window_.get(), [&](bool ok) {
            if (!ok || closed) return;
            closed = true;
            window_->close();  // after the window's own onLoaded, before its layout steps
        });
        QSignalSpy finished(window_.get(), &MainWindow::scenarioLoaded);
        window_->openScenario(testing::scenarioPath("testing"));
        QVERIFY(finished.wait(60000));
        QVERIFY(closed);
        QCOMPARE(finished.front().front().toBool(), false);  // closed before it finished

        QVERIFY(consoleHiddenInANewWindow());
    }

    // The spring's closed form x(t) = cos(2t) (k = 4 N/m, m = 1 kg) checks the plotted past.
    void plotsShowThePastAndThereAreSeveral() {
        SimulationWorker* worker = window_->worker();
        worker->runUntil(secondsToNanoseconds(3.0));
        QTRY_VERIFY(worker->frame().simulationTime >= secondsToNanoseconds(3.0) &&
                    worker->state() != SimulatorState::Executing);
        plots::PlotDocks* plots = window_->feature<plots::PlotsFeature>()->docks();
        QVERIFY(plots->plotField(QStringLiteral("Spring.Osc_Y_Position")));
        plots::PlotPanel* first = plots->first();
        // Opened late, the plot has the run from t = 0 (every 0.1 s instant) from the history.
        const QList<QPointF> past = first->points(0);
        QVERIFY2(past.size() >= 31, qPrintable(QString::number(past.size())));
        QCOMPARE(past.front().x(), 0.0);
        for (const QPointF& p : past) QVERIFY(std::abs(p.y() - std::cos(2.0 * p.x())) < 1e-12);
        QVERIFY(std::abs(past.back().x() - 3.0) < 1e-9);
        // A field the scenario lacks: refused.
        QVERIFY(!plots->plotField(QStringLiteral("No.Such_Field")));

        // A second plot; the tree's "Plot" goes to the plot used last.
        plots->newPlotAction()->trigger();
        QCOMPARE(plots->plots().size(), std::size_t(2));
        QVERIFY(plots->plotField(QStringLiteral("Body.Spin_Y_Attitude")));
        QCOMPARE(plots->plots()[1]->seriesCount(), 4);  // a quaternion: four series
        QCOMPARE(first->seriesCount(), 1);

        // A field dropped from the tree onto the first plot.
        QMimeData mime;
        mime.setData(QString::fromLatin1(views::ModelTreeModel::kFieldPathsMimeType),
                     QByteArrayLiteral("Ticks.Cnt_Y_Count"));
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton,
                              Qt::NoModifier);
        QApplication::sendEvent(first, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(first, &drop);
        QCOMPARE(first->seriesCount(), 2);
        QCOMPARE(first->fieldPaths(), QStringList({QStringLiteral("Spring.Osc_Y_Position"),
                                                   QStringLiteral("Ticks.Cnt_Y_Count")}));

        // The wheel zooms the time axis and the plot stops following the data.
        first->show();
        QTRY_VERIFY(first->chartView()->width() > 100);
        const double before = first->timeAxis()->max() - first->timeAxis()->min();
        const QPointF centre = first->chartView()->viewport()->rect().center();
        QWheelEvent wheel(centre, first->chartView()->viewport()->mapToGlobal(centre), QPoint(),
                          QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(first->chartView()->viewport(), &wheel);
        QVERIFY(!first->isFollowing());
        const double after = first->timeAxis()->max() - first->timeAxis()->min();
        QVERIFY(std::abs(after - before / (1.25 * 1.25)) < 1e-6 * before);
        first->setFollowing(true);

        // The plots and their fields are part of the layout.
        window_->close();
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, testing::scenarioPath("testing")));
        plots = window_->feature<plots::PlotsFeature>()->docks();
        QCOMPARE(plots->plots().size(), std::size_t(2));
        QCOMPARE(plots->first()->seriesCount(), 2);
        QCOMPARE(plots->plots()[1]->fieldPaths(),
                 QStringList{QStringLiteral("Body.Spin_Y_Attitude")});
    }

    // What a long session accumulates is bounded (issue 21's soak): the event log, the console's
    // history, the field history and the plots each keep the newest up to their cap.
    void aLongRunKeepsItsRecordsBounded() {
        // The event log: the oldest rows go, in blocks as the worker delivers them.
        views::EventLogModel log(window_->logPanel()->model()->limit());
        const std::size_t entries = log.limit() + 100;
        for (std::size_t i = 0; i < entries;) {
            std::vector<LogEntry> block;
            for (; i < entries && block.size() < 1000; ++i) {
                block.push_back({i, 0, {}, LogLevel::Info, "Test", "entry " + std::to_string(i)});
            }
            log.append(block);
        }
        QCOMPARE(std::size_t(log.rowCount()), log.limit());
        QCOMPARE(log.entry(0).message, std::string("entry 100"));
        QCOMPARE(log.entry(log.rowCount() - 1).message, "entry " + std::to_string(entries - 1));

        // The console's history: the newest lines.
        auto* input = window_->console()->findChild<views::HistoryLineEdit*>();
        QVERIFY(input);
        const qsizetype lines = views::HistoryLineEdit::kMaxLines + 100;
        for (qsizetype i = 0; i < lines; ++i) input->remember(QStringLiteral("set X %1").arg(i));
        QCOMPARE(input->history().size(), views::HistoryLineEdit::kMaxLines);
        QCOMPARE(input->history().front(), QStringLiteral("set X 100"));
        QCOMPARE(input->history().back(), QStringLiteral("set X %1").arg(lines - 1));

        // The field history over 10000 instants: at most its capacity, from t = 0 to the newest.
        SimulationWorker* worker = window_->worker();
        worker->runUntil(secondsToNanoseconds(1000.0));
        QTRY_VERIFY_WITH_TIMEOUT(worker->frame().simulationTime >= secondsToNanoseconds(1000.0) &&
                                     worker->state() != SimulatorState::Executing,
                                 60000);
        const FieldHistory& history = worker->history();
        QVERIFY2(history.sampleCount() <= FieldHistory::kCapacity,
                 qPrintable(QString::number(history.sampleCount())));
        const auto position = findFieldIndex(worker->layout(), "Spring.Osc_Y_Position");
        QVERIFY(position);
        const QList<QPointF> past = history.series(*position, 0);
        QCOMPARE(past.front().x(), 0.0);
        QCOMPARE(past.back().x(), 1000.0);

        // A plot of it, run on: at most its points, the newest kept.
        plots::PlotPanel* plot = window_->feature<plots::PlotsFeature>()->docks()->first();
        QVERIFY(plot->addField(QStringLiteral("Spring.Osc_Y_Position")));
        QVERIFY(plot->points(0).size() <= plots::PlotPanel::kMaxPoints);
        for (double until : {1200.0, 1400.0}) {
            worker->runUntil(secondsToNanoseconds(until));
            QTRY_VERIFY_WITH_TIMEOUT(
                worker->frame().simulationTime >= secondsToNanoseconds(until) &&
                    worker->state() != SimulatorState::Executing,
                60000);
            QTest::qWait(2 * plots::PlotPanel::kFlushMs);  // the chart has taken the points
            QVERIFY2(plot->points(0).size() <= plots::PlotPanel::kMaxPoints,
                     qPrintable(QString::number(plot->points(0).size())));
            QCOMPARE(plot->points(0).back().x(), until);
        }
        QVERIFY(history.sampleCount() <= FieldHistory::kCapacity);
    }

    // View > Save layout as scenario default writes workbench.ini beside the scenario; someone
    // without a layout of their own then gets its docks, plots and bound widgets.
    void theScenarioCarriesADefaultLayout() {
        QTemporaryDir copy;
        const QString scenario = copyOfTesting(copy);
        QVERIFY(!scenario.isEmpty());
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, scenario));
        window_->findChild<QDockWidget*>(QStringLiteral("ConsoleDock"))->hide();
        QVERIFY(window_->feature<plots::PlotsFeature>()->docks()->plotField(
            QStringLiteral("Spring.Osc_Y_Position")));
        binding::BindingSpec spec;
        spec.fieldPath = QStringLiteral("Spring.Osc_P_Mass");
        spec.widgetType = QStringLiteral("Slider");
        QVERIFY(window_->bindings()->bind(spec));
        QString error;
        QVERIFY2(window_->saveLayoutAsScenarioDefault(&error), qPrintable(error));
        const QString ini = QDir(scenario).filePath(QStringLiteral("workbench.ini"));
        QVERIFY(QFile::exists(ini));
        QFile text(ini);
        QVERIFY(text.open(QIODevice::ReadOnly));
        QVERIFY(text.readAll().contains("Spring.Osc_P_Mass"));  // bindings read as text

        window_->close();
        LayoutStore(scenario).forgetUserLayout();  // a colleague: no layout of their own
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(testing::openAndWait(*window_, scenario));
        QVERIFY(window_->findChild<QDockWidget*>(QStringLiteral("ConsoleDock"))->isHidden());
        QCOMPARE(window_->feature<plots::PlotsFeature>()->docks()->first()->fieldPaths(),
                 QStringList{QStringLiteral("Spring.Osc_Y_Position")});
        QCOMPARE(window_->bindings()->bindings().size(), std::size_t(1));
        QCOMPARE(window_->bindings()->bindings().front()->spec().fieldPath, spec.fieldPath);
    }

    // Closing answers what is still pending; a reply that posts again then (the scheduler panel
    // reads again on its answer) is refused at once. It was pushed onto the list being answered:
    // a use after free once the list grew (AddressSanitizer, test_gui_panels), and the new task
    // was dropped without an answer.
    void aReplyPostingAgainWhileClosingIsRefused() {
        SimulationWorker* worker = window_->worker();
        const auto nothing = [](Simulator&) { return Result::success(); };
        int replies = 0;
        int refusals = 0;
        for (int i = 0; i < 8; ++i) {
            worker->runTask(nothing, [&](const Result&) {
                ++replies;
                worker->runTask(nothing, [&](const Result& again) {
                    if (!again.ok) ++refusals;
                });
            });
        }
        worker->close();
        QCOMPARE(replies, 8);
        QCOMPARE(refusals, 8);
    }

    // A branch opens the open scenario again. Its rows the same, nothing of the window is made
    // again: the tree keeps what the user expanded, the plots their fields (and show the new
    // run), and the window is never held from painting (MainWindow::onLoaded).
    void aReopenKeepsTheTreeAndThePlotsAsTheyAre() {
        views::ModelTreePanel* tree = window_->treePanel();
        const QModelIndex spring = tree->viewIndexOfPath(QStringLiteral("Spring"));
        tree->view()->expand(spring);
        SimulationWorker* worker = window_->worker();
        const auto ranTo = [worker](double seconds) {
            worker->runUntil(secondsToNanoseconds(seconds));
            return QTest::qWaitFor([&] {
                return worker->frame().simulationTime >= secondsToNanoseconds(seconds) &&
                       worker->state() != SimulatorState::Executing;
            });
        };
        QVERIFY(ranTo(3.0));
        plots::PlotDocks* plots = window_->feature<plots::PlotsFeature>()->docks();
        plots->restoreFieldLists({});  // one plot, empty: the earlier tests' are in the layout
        QVERIFY(plots->plotField(QStringLiteral("Spring.Osc_Y_Position")));
        plots::PlotPanel* plot = plots->first();
        const QVariantList fields = plots->fieldLists();
        QVERIFY(plot->points(0).size() >= 31);  // the run's past, from the field history
        const QPointer<QAbstractSeries> line = plot->chartView()->chart()->series().front();

        int heldTurns = 0;
        QVERIFY(
            testing::openCountingHeldTurns(*window_, testing::scenarioPath("testing"), &heldTurns));
        QCOMPARE(heldTurns, 0);
        QVERIFY(tree->view()->isExpanded(tree->viewIndexOfPath(QStringLiteral("Spring"))));
        QCOMPARE(plots->first(), plot);
        QCOMPARE(plots->fieldLists(), fields);
        QVERIFY(line);  // the same series, not made again
        QCOMPARE(plot->chartView()->chart()->series().front(), line.data());
        QVERIFY(plot->points(0).size() <= 1);  // the old run's points went with it
        QVERIFY(ranTo(3.0));
        QTest::qWait(2 * plots::PlotPanel::kFlushMs);  // the chart has taken the points
        // The new run's, from t = 0: the spring's closed form x(t) = cos(2t) (k = 4 N/m, m = 1 kg).
        const QList<QPointF> again = plot->points(0);
        QVERIFY2(again.size() >= 2, qPrintable(QString::number(again.size())));
        QCOMPARE(again.front().x(), 0.0);
        for (const QPointF& p : again) QVERIFY(std::abs(p.y() - std::cos(2.0 * p.x())) < 1e-12);
    }

    // The same scenario with other rows (its file changed) is laid out again, as another one is:
    // the binding made again from the saved layout, and painting held while that is done.
    void aReopenOfAChangedScenarioRestoresItsLayout() {
        QTemporaryDir copy;
        const QString scenario = copyOfTesting(copy);
        QVERIFY(!scenario.isEmpty());
        QVERIFY(testing::openAndWait(*window_, scenario));
        const binding::BindingSpec spec = gainSlider();
        const QPointer<QWidget> widget = window_->bindings()->bind(spec)->widget();
        QVERIFY(widget);
        QVERIFY(appendToScenario(scenario, "model Extra : Counter\n"));
        int heldTurns = 0;
        QVERIFY(testing::openCountingHeldTurns(*window_, scenario, &heldTurns));
        QVERIFY(heldTurns > 0);
        QVERIFY(window_->treeModel()->indexOfPath(QStringLiteral("Extra")).isValid());
        QVERIFY(!widget);  // made again, from the layout saved at the reopen
        QCOMPARE(window_->bindings()->bindings().size(), std::size_t{1});
        QCOMPARE(window_->bindings()->bindings().front()->spec().fieldPath, spec.fieldPath);
    }

    // A reopen whose load fails leaves no widget bound to nothing: the kept docks go.
    void aFailedReopenLeavesNoUnboundWidget() {
        QTemporaryDir copy;
        const QString scenario = copyOfTesting(copy);
        QVERIFY(!scenario.isEmpty());
        QVERIFY(testing::openAndWait(*window_, scenario));
        const binding::BindingSpec spec = gainSlider();
        const QPointer<QWidget> widget = window_->bindings()->bind(spec)->widget();
        QVERIFY(widget);
        QVERIFY(appendToScenario(scenario, "model Extra : NoSuchModelType\n"));
        QVERIFY(!testing::openAndWait(*window_, scenario));
        QTRY_VERIFY(!widget);
        QVERIFY(window_->bindings()->bindings().empty());
        for (const QDockWidget* dock : window_->findChildren<QDockWidget*>()) {
            QVERIFY2(!dock->objectName().startsWith(QStringLiteral("BindingDock")),
                     qPrintable(dock->objectName()));
        }
    }

    // File > Store snapshot, Restore snapshot, Record session and Open session: each shows a
    // dialog kept for it (a new one at each store was the soak's worst stall after a store),
    // set up for its choice, and each opens where the last choice of any went, as Qt's static
    // dialogs did.
    void eachFileChoiceKeepsItsOwnDialog() {
        QTemporaryDir dir;
        const QString snapshot = QDir(dir.path()).filePath(QStringLiteral("kept.lsnap"));

        const ShownDialog store = answerFileDialog(QStringLiteral("&Store snapshot…"), snapshot);
        QVERIFY(store.dialog);
        QCOMPARE(store.acceptMode, QFileDialog::AcceptSave);
        QCOMPARE(store.fileMode, QFileDialog::AnyFile);
        QVERIFY(!store.foldersOnly);
        QCOMPARE(store.filters, QStringList{QStringLiteral("Leme snapshots (*.lsnap)")});
        QCOMPARE(store.typedName, QStringLiteral("snapshot.lsnap"));
        QTRY_VERIFY(QFileInfo(snapshot).size() > 0);  // the worker stored it

        const ShownDialog restore = answerFileDialog(QStringLiteral("&Restore snapshot…"), {});
        QVERIFY(restore.dialog && restore.dialog != store.dialog);
        QCOMPARE(restore.acceptMode, QFileDialog::AcceptOpen);
        QCOMPARE(restore.fileMode, QFileDialog::ExistingFile);
        QCOMPARE(restore.folder, dir.path());    // where the store went
        QCOMPARE(restore.typedName, QString());  // nothing proposed to open

        const ShownDialog record = answerFileDialog(QStringLiteral("Record s&ession…"), {});
        QCOMPARE(record.acceptMode, QFileDialog::AcceptSave);
        QVERIFY(record.foldersOnly);
        QCOMPARE(record.typedName, QStringLiteral("session"));
        QCOMPARE(record.folder, dir.path());

        const ShownDialog session = answerFileDialog(QStringLiteral("Open &session…"), {});
        QCOMPARE(session.fileMode, QFileDialog::Directory);
        QVERIFY(session.foldersOnly);

        // The second store: the same dialog, the name proposed again over the one typed.
        const ShownDialog again = answerFileDialog(QStringLiteral("&Store snapshot…"), {});
        QCOMPARE(again.dialog, store.dialog);
        QCOMPARE(again.typedName, QStringLiteral("snapshot.lsnap"));
        QCOMPARE(again.folder, dir.path());
        QCOMPARE(answerFileDialog(QStringLiteral("&Restore snapshot…"), {}).dialog, restore.dialog);
    }

  private:
    // The "testing" scenario (and the common files it includes) copied into `dir`; its path.
    static QString copyOfTesting(const QTemporaryDir& dir) {
        const QDir root(QStringLiteral(LEME_SOURCE_DIR));
        for (const char* folder : {"testing", "common"}) {
            QDir(dir.path()).mkpath(QLatin1String(folder));
            const QDir from(root.filePath(QStringLiteral("scenarios/") + QLatin1String(folder)));
            for (const QString& file : from.entryList(QDir::Files)) {
                if (!QFile::copy(
                        from.filePath(file),
                        QDir(dir.path()).filePath(QLatin1String(folder) + QLatin1Char('/') + file)))
                    return {};
            }
        }
        return QDir(dir.path()).filePath(QStringLiteral("testing"));
    }

    // What a file dialog showed when it came up.
    struct ShownDialog {
        QFileDialog* dialog = nullptr;
        QFileDialog::AcceptMode acceptMode = QFileDialog::AcceptOpen;
        QFileDialog::FileMode fileMode = QFileDialog::AnyFile;
        bool foldersOnly = false;
        QStringList filters;
        QString folder;
        QString typedName;  // the name box's text: the proposed name
    };

    // Triggers the window's action `text` and answers the file dialog it shows: `path` typed in
    // its name box and accepted once the dialog takes it as its choice, or, `path` empty, rejected.
    ShownDialog answerFileDialog(const QString& text, const QString& path) {
        QAction* action = nullptr;
        for (QAction* a : window_->findChildren<QAction*>()) {
            if (a->text() == text) action = a;
        }
        if (!action) return {};
        ShownDialog shown;
        QTimer answer;
        answer.setInterval(20);
        connect(&answer, &QTimer::timeout, [&] {
            auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
            if (!dialog || !dialog->isVisible()) return;
            auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            if (!shown.dialog) {
                shown = {dialog,
                         dialog->acceptMode(),
                         dialog->fileMode(),
                         dialog->testOption(QFileDialog::ShowDirsOnly),
                         dialog->nameFilters(),
                         dialog->directory().absolutePath(),
                         name ? name->text() : QString()};
            }
            if (path.isEmpty()) {
                answer.stop();
                dialog->reject();
            } else if (dialog->selectedFiles().value(0) != path) {
                if (name) name->setText(path);
            } else {
                answer.stop();
                static_cast<QDialog*>(dialog)->accept();  // QFileDialog's accept is protected
            }
        });
        answer.start();
        action->trigger();  // the dialog's own loop runs here, and the timer in it
        return shown;
    }

    static binding::BindingSpec gainSlider() {
        binding::BindingSpec spec;
        spec.fieldPath = QStringLiteral("Sensor.Gain_P_Gain");
        spec.widgetType = QStringLiteral("Slider");
        return spec;
    }

    static bool appendToScenario(const QString& scenario, const char* text) {
        QFile file(QDir(scenario).filePath(QStringLiteral("scenario.leme")));
        return file.open(QIODevice::Append) && file.write(text) > 0;
    }

    // A new window on "testing" (the saved layout as the next start reads it): whether its
    // console is hidden. It is shown again after, for the tests that follow.
    bool consoleHiddenInANewWindow() {
        window_ = std::make_unique<MainWindow>();
        window_->show();
        if (!testing::openAndWait(*window_, testing::scenarioPath("testing"))) return false;
        auto* console = window_->findChild<QDockWidget*>(QStringLiteral("ConsoleDock"));
        const bool hidden = console && console->isHidden();
        if (console) console->show();
        return hidden;
    }

    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(WorkbenchTest)
#include "test_gui_workbench.moc"
