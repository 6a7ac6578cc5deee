#include <QApplication>
#include <QKeyEvent>
#include <QTest>

#include "widget_test_support.h"
#include "widgets/toggle_widget.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

class ToggleWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void setValueDoesNotEmit() {
        ToggleWidget toggle;
        Recorder<bool> changes;
        connect(&toggle, &ToggleWidget::valueChanged, [&](bool v) { changes(v); });
        toggle.setValue(true);
        QCOMPARE(toggle.value(), true);
        toggle.setValue(false);
        QCOMPARE(toggle.value(), false);
        QCOMPARE(changes.count, 0);
    }

    void clickAndSpaceFlipTheValue() {
        ToggleWidget toggle;
        QVERIFY(test::showForTest(toggle, {120, 32}));
        Recorder<bool> changes;
        connect(&toggle, &ToggleWidget::valueChanged, [&](bool v) { changes(v); });
        QTest::mouseClick(&toggle, Qt::LeftButton, Qt::NoModifier, QPoint(20, 16));
        QCOMPARE(changes.count, 1);
        QCOMPARE(changes.last, true);
        QTest::keyClick(&toggle, Qt::Key_Space);
        QCOMPARE(changes.count, 2);
        QCOMPARE(toggle.value(), false);
    }

    void takesSpaceBeforeTheWindowsShortcuts() {
        // A window's Space shortcut (Leme's Run/Hold) must not steal the focused toggle's key.
        ToggleWidget toggle;
        QKeyEvent override(QEvent::ShortcutOverride, Qt::Key_Space, Qt::NoModifier,
                           QStringLiteral(" "));
        override.ignore();
        QApplication::sendEvent(&toggle, &override);
        QVERIFY(override.isAccepted());
        QKeyEvent other(QEvent::ShortcutOverride, Qt::Key_Space, Qt::ControlModifier);
        other.ignore();
        QApplication::sendEvent(&toggle, &other);
        QVERIFY(!other.isAccepted());
    }

    void renders() {
        ToggleWidget toggle;
        toggle.setStateTexts(QStringLiteral("Eclipse"), QStringLiteral("Sunlit"));
        toggle.setValue(true);
        QVERIFY(test::showForTest(toggle, {140, 32}));
        QVERIFY(test::distinctColours(test::saveScreenshot(toggle, QStringLiteral("toggle"))) > 5);
    }
};

LEME_WIDGET_TEST(ToggleWidgetTest);
#include "test_toggle_widget.moc"
