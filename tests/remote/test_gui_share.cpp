// The workbench's Share action (issue 19): the remote server on the simulation the workbench
// runs. A WebSocket client with the shown token steers it, the kernel's value follows, the panel
// lists the client, and reopening the scenario shares the new one.

#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QtTest>
#include <atomic>

#include "app/gui/share/qr_code.h"
#include "app/gui/share/share_feature.h"
#include "app/gui/share/share_panel.h"
#include "tests/gui/gui_test_support.h"
#include "tests/remote/remote_test_client.h"

using namespace leme;
using namespace leme::gui;
using leme::remote::testing::TestClient;

class TestGuiShare : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void initTestCase() {
        QVERIFY(settingsDir_.isValid());
        gui::testing::useTemporarySettings(settingsDir_);
        gui::testing::pinGlDriverForLeakReport();  // Mesa, if GL is found (gui_test_support.h)
        window_ = std::make_unique<MainWindow>();
        window_->show();
        QVERIFY(gui::testing::openAndWait(*window_, gui::testing::scenarioPath("baseline")));
    }
    void cleanupTestCase() { window_.reset(); }

    void aClientSteersTheWorkbenchSimulation();
    void reopeningSharesTheNewScenario();
    void qrCodeHasItsQuietZone();

  private:
    share::ShareFeature* feature() { return window_->feature<share::ShareFeature>(); }
    QTemporaryDir settingsDir_;
    std::unique_ptr<MainWindow> window_;
};

void TestGuiShare::aClientSteersTheWorkbenchSimulation() {
    QVERIFY(feature());
    feature()->action()->trigger();
    window_->findChild<QSpinBox*>("sharePort")->setValue(0);  // any free port: 8080 may be taken
    feature()->start();
    QVERIFY(feature()->server());
    const QString address = window_->findChild<QLineEdit*>("shareAddress")->text();
    const QString token = window_->findChild<QLineEdit*>("shareToken")->text();
    QVERIFY(address.startsWith("http://127.0.0.1:"));
    QVERIFY(address.endsWith("/?token=" + token));
    QVERIFY(!window_->findChild<QLabel*>("shareQrCode")->pixmap().isNull());

    TestClient phone;
    QVERIFY(phone.open(feature()->server()->port(), token));
    QVERIFY(phone.hello("phone"));
    QVERIFY(QTest::qWaitFor([&] { return feature()->panel()->clientCount() == 1; }, 3000));
    // LEME_SHARE_SCREENSHOT=FILE.png keeps a picture of the dock (docs/remote.md has one).
    if (const QString shot = qEnvironmentVariable("LEME_SHARE_SCREENSHOT"); !shot.isEmpty()) {
        QWidget* dock = window_->findChild<QWidget*>("ShareDock");
        dock->resize(420, 640);
        QTest::qWait(100);
        QVERIFY(dock->grab().save(shot));
    }
    phone.sendJson({{"type", "steer"},
                    {"id", 1},
                    {"command", "set SunIrradiance.SunIrr_P_SolarConstant 1111"}});
    const auto answer = phone.answer(1);
    QVERIFY(answer);
    QVERIFY2(answer->value("ok").toBool(), qPrintable(answer->value("error").toString()));
    QCOMPARE(gui::testing::kernelValue(*window_->worker(), "SunIrradiance.SunIrr_P_SolarConstant"),
             QStringLiteral("1111"));
    // Journaled with its sender, beside whatever the workbench itself sent.
    // Written on the simulation thread, where the task runs, and read here: atomic (TSan).
    std::atomic<bool> found{false};
    window_->worker()->runTask(
        [&found](Simulator& sim) {
            bool any = false;
            for (const JournalEntry& e : sim.journal()) any |= e.command.origin == "remote:phone";
            found = any;
            return Result::success();
        },
        {});
    QVERIFY(QTest::qWaitFor([&] { return found.load(); }, 3000));
    // The watch-only address lets a client watch and not steer.
    const QString watch = window_->findChild<QLineEdit*>("shareWatchAddress")->text();
    QVERIFY(watch.contains("/?token="));
    TestClient audience;
    QVERIFY(audience.open(feature()->server()->port(), watch.section("token=", 1)));
    QVERIFY(audience.hello("audience"));
    audience.sendJson(
        {{"type", "steer"}, {"id", 2}, {"command", "set SunIrradiance.SunIrr_P_SolarConstant 1"}});
    QVERIFY(audience.answered(2, false));
    audience.socket.close();
    phone.socket.close();
    QVERIFY(QTest::qWaitFor([&] { return feature()->panel()->clientCount() == 0; }, 3000));
}

void TestGuiShare::reopeningSharesTheNewScenario() {
    QVERIFY(feature()->server());
    QVERIFY(gui::testing::openAndWait(*window_, gui::testing::scenarioPath("baseline")));
    QVERIFY(feature()->server());
    TestClient again;
    QVERIFY(again.open(feature()->server()->port(),
                       window_->findChild<QLineEdit*>("shareToken")->text()));
    QVERIFY(again.hello("again"));
    again.sendJson({{"type", "subscribe"},
                    {"id", 1},
                    {"fields", QJsonArray{"SunIrradiance.SunIrr_P_SolarConstant"}}});
    // The new simulation: the baseline's own value again, not the steered one.
    QVERIFY(again.waitFor("frame", [](const QJsonObject& m) {
        return m.value("values")
                   .toObject()
                   .value("SunIrradiance.SunIrr_P_SolarConstant")
                   .toDouble() == 1361.0;
    }));
    feature()->stop();
    QVERIFY(!feature()->server());
}

// ISO/IEC 18004: a version-1 code is 21 modules; with the 4-module quiet zone, 29.
void TestGuiShare::qrCodeHasItsQuietZone() {
    const QImage image = share::qrCodeImage(QStringLiteral("leme"), 3);
    QCOMPARE(image.width(), 29 * 3);
    QCOMPARE(image.height(), 29 * 3);
    for (int i = 0; i < image.width(); ++i) {
        QCOMPARE(image.pixel(i, 0), qRgb(255, 255, 255));
        QCOMPARE(image.pixel(0, i), qRgb(255, 255, 255));
    }
    QCOMPARE(image.pixel(4 * 3, 4 * 3), qRgb(0, 0, 0));  // the finder pattern's corner
}

QTEST_MAIN(TestGuiShare)
#include "test_gui_share.moc"
