// The model tree's paint (issue 21's stall goal): one whole repaint of the tree's viewport, as a
// reload, a layout change or a forcing change asks for, and the value column's alone, as every
// frame does. The tree is the baseline's, opened one level deep, in a 900 x 1000 panel (68 rows
// on screen: about the tree dock of a 1920 x 1080 window with the other docks hidden).
//   QT_QPA_PLATFORM=offscreen build/release/bench/bench_model_tree

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QHeaderView>
#include <QTreeView>

#include "kernel/scenario_loader.h"
#include "tests/test_support.h"
#include "views/model_tree_model.h"
#include "views/model_tree_panel.h"
#include "views/model_tree_structure.h"
#include "views/simulation_frame.h"

namespace {

using namespace leme;

struct Tree {
    std::unique_ptr<Simulator> simulator;
    views::FrameLayout layout;
    views::SimulationFrame frame;
    views::ModelTreeModel model;
    views::ModelTreePanel panel{&model};

    Tree() {
        LoadedScenario loaded =
            loadScenario(LEME_SOURCE_DIR "/scenarios/baseline", testing::allModels());
        if (!loaded.simulator) throw std::runtime_error(loaded.errors.front());
        simulator = std::move(loaded.simulator);
        simulator->run(1'000'000'000);
        layout = views::FrameLayout(simulator->fields());
        layout.capture(*simulator, frame);
        model.setStructure(views::ModelTreeStructure::read(*simulator), &layout, nullptr);
        model.showFrame(frame);
        panel.resize(900, 1000);
        panel.show();
        QApplication::processEvents();
    }
};

void BM_TreeWholePaint(benchmark::State& state) {
    Tree tree;
    QWidget* viewport = tree.panel.view()->viewport();
    for (auto _ : state) viewport->repaint();
    state.counters["rows_on_screen"] =
        double(viewport->height()) / tree.panel.view()->sizeHintForRow(0);
}
BENCHMARK(BM_TreeWholePaint)->Unit(benchmark::kMillisecond);

void BM_TreeValueColumnPaint(benchmark::State& state) {
    Tree tree;
    QTreeView* view = tree.panel.view();
    const QHeaderView* header = view->header();
    const QRect values(header->sectionViewportPosition(views::ModelTreeModel::ValueColumn), 0,
                       header->sectionSize(views::ModelTreeModel::ValueColumn),
                       view->viewport()->height());
    for (auto _ : state) view->viewport()->repaint(values);
}
BENCHMARK(BM_TreeValueColumnPaint)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
