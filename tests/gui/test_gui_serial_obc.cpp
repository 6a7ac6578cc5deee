// The serial OBC panel: connect sends the line settings and the switch as steering commands on
// ObcIF's parameters, in that order, and the panel shows the link state and the last frames from
// the simulation frames. References: the values typed in the panel (identity); the protocol's
// sync bytes EB 90 and sensor type 01 at the start of the last sent frame.
#include <QComboBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QtTest>
#include <memory>

#include "app/gui/serial_obc/serial_obc_panel.h"
#include "kernel/simulator.h"
#include "models/hitl/obc_if.h"
#include "models/testing/counter.h"
#include "views/command_sender.h"

namespace {

using namespace leme;

// Applies commands to the simulator at once, as the worker would between instants.
class DirectSender : public views::CommandSender {
  public:
    explicit DirectSender(Simulator& sim) : sim_(sim) {}
    void send(const SteeringCommand& command, Answer answer) override {
        sent.push_back(command.target + " " + command.value.toText());
        answer(sim_.execute(command));
    }
    std::vector<std::string> sent;

  private:
    Simulator& sim_;
};

std::unique_ptr<Simulator> withObcIf() {
    auto sim = std::make_unique<Simulator>();
    sim->addModel(std::make_unique<models::ObcIF>("ObcIF"));
    sim->configure();
    sim->connect();
    auto& task = sim->scheduler().addTask("Link", {sim->findEntryPoint("ObcIF.Step")});
    sim->scheduler().schedule(task, 0, 100'000'000, -1);
    sim->initialise();
    return sim;
}

}  // namespace

class SerialObcPanelTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void connectSendsTheSettingsThenTheSwitch() {
        auto sim = withObcIf();
        DirectSender sender(*sim);
        views::FrameLayout layout(sim->fields());
        gui::serial_obc::SerialObcPanel panel(&sender);
        panel.setFrameLayout(&layout);
        QVERIFY(panel.hasLink());
        panel.findChild<QComboBox*>(QStringLiteral("port"))
            ->setCurrentText(QStringLiteral("/dev/leme no such port"));
        panel.findChild<QPushButton*>(QStringLiteral("connect"))->click();
        const std::vector<std::string> expected = {
            "ObcIF.ObcIF_P_Device \"/dev/leme no such port\"", "ObcIF.ObcIF_P_Baud 115200",
            "ObcIF.ObcIF_P_Parity None", "ObcIF.ObcIF_P_FlowControl None",
            "ObcIF.ObcIF_P_Connect true"};
        QCOMPARE(sender.sent, expected);
        QCOMPARE(QString::fromStdString(sim->findField("ObcIF.ObcIF_P_Device")->valueText()),
                 QStringLiteral("\"/dev/leme no such port\""));
        QVERIFY(panel.findChild<QLabel*>(QStringLiteral("answer"))->text().isEmpty());

        panel.findChild<QPushButton*>(QStringLiteral("disconnect"))->click();
        QCOMPARE(sender.sent.back(), std::string("ObcIF.ObcIF_P_Connect false"));
    }

    void showsTheStateAndTheLastFrames() {
        auto sim = withObcIf();
        DirectSender sender(*sim);
        views::FrameLayout layout(sim->fields());
        gui::serial_obc::SerialObcPanel panel(&sender);
        panel.setFrameLayout(&layout);
        panel.show();
        QVERIFY(sim->step());  // one sensor frame built (no device: not sent)
        views::SimulationFrame frame;
        layout.capture(*sim, frame);
        panel.showFrame(frame);
        QCOMPARE(panel.findChild<QLabel*>(QStringLiteral("state"))->text(),
                 QStringLiteral("Not connected"));
        const QString frames =
            panel.findChild<QPlainTextEdit*>(QStringLiteral("frames"))->toPlainText();
        QVERIFY2(frames.startsWith(QStringLiteral("sent      EB 90 01 00 00 34")),
                 qPrintable(frames));
        QVERIFY(panel.findChild<QLabel*>(QStringLiteral("stats"))
                    ->text()
                    .contains(QStringLiteral("Frames sent 0")));
    }

    void aScenarioWithoutObcIfDisablesThePanel() {
        Simulator sim;
        sim.addModel(std::make_unique<models::Counter>("C"));
        sim.configure();
        sim.connect();
        sim.initialise();
        DirectSender sender(sim);
        views::FrameLayout layout(sim.fields());
        gui::serial_obc::SerialObcPanel panel(&sender);
        panel.setFrameLayout(&layout);
        QVERIFY(!panel.hasLink());
        QVERIFY(!panel.findChild<QPushButton*>(QStringLiteral("connect"))->isEnabled());
        QCOMPARE(panel.findChild<QLabel*>(QStringLiteral("state"))->text(),
                 QStringLiteral("This scenario has no ObcIF model."));
    }
};

QTEST_MAIN(SerialObcPanelTest)
#include "test_gui_serial_obc.moc"
