#include <QDoubleSpinBox>
#include <QTest>

#include "widget_test_support.h"
#include "widgets/quaternion_math.h"
#include "widgets/quaternion_widget.h"

using namespace leme::widgets;
using leme::widgets::test::Recorder;

namespace {

double quatNorm(const Quat& q) {
    return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

// Rz(yaw) * Ry(pitch) * Rx(roll) applied to v, written out as matrices: an independent check of
// the quaternion composition.
Vec3 rotateByMatrices(double yaw, double pitch, double roll, const Vec3& v) {
    const Vec3 afterRoll{v[0], std::cos(roll) * v[1] - std::sin(roll) * v[2],
                         std::sin(roll) * v[1] + std::cos(roll) * v[2]};
    const Vec3 afterPitch{std::cos(pitch) * afterRoll[0] + std::sin(pitch) * afterRoll[2],
                          afterRoll[1],
                          -std::sin(pitch) * afterRoll[0] + std::cos(pitch) * afterRoll[2]};
    return {std::cos(yaw) * afterPitch[0] - std::sin(yaw) * afterPitch[1],
            std::sin(yaw) * afterPitch[0] + std::cos(yaw) * afterPitch[1], afterPitch[2]};
}

}  // namespace

class QuaternionWidgetTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void setValueNormalisesAndDoesNotEmit() {
        QuaternionWidget widget;
        Recorder<Quat> changes;
        connect(&widget, &QuaternionWidget::valueChanged, [&](const Quat& v) { changes(v); });
        const Quat unit{0.0, 0.0, std::sin(0.25), std::cos(0.25)};
        widget.setValue(unit);
        QCOMPARE(widget.value(), unit);
        widget.setValue({0.0, 0.0, 3.0, 4.0});
        QCOMPARE(widget.value(), (Quat{0.0, 0.0, 0.6, 0.8}));
        widget.setValue({0.0, 0.0, 0.0, 0.0});
        QCOMPARE(widget.value(), kIdentityQuat);
        QCOMPARE(changes.count, 0);
    }

    void euler321MatchesAKnownRotation() {
        const Quat yaw90 = fromEuler321({radians(90.0), 0.0, 0.0});
        QVERIFY(std::abs(yaw90[2] - std::sqrt(0.5)) < 1e-15);
        QVERIFY(std::abs(yaw90[3] - std::sqrt(0.5)) < 1e-15);
        const Vec3 x = rotate(yaw90, {1, 0, 0});
        QVERIFY(std::abs(x[1] - 1.0) < 1e-15);  // body X points along reference Y

        const double yaw = radians(30.0), pitch = radians(20.0), roll = radians(10.0);
        const Quat q = fromEuler321({yaw, pitch, roll});
        for (const Vec3& v : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}, Vec3{0.3, -0.5, 0.8}}) {
            const Vec3 expected = rotateByMatrices(yaw, pitch, roll, v);
            const Vec3 actual = rotate(q, v);
            for (std::size_t i = 0; i < 3; ++i) QVERIFY(std::abs(actual[i] - expected[i]) < 1e-14);
        }
        const Euler321 back = toEuler321(q);
        QVERIFY(std::abs(back.yaw - yaw) < 1e-14);
        QVERIFY(std::abs(back.pitch - pitch) < 1e-14);
        QVERIFY(std::abs(back.roll - roll) < 1e-14);
    }

    void eulerFieldsSetTheQuaternion() {
        QuaternionWidget widget;
        Recorder<Quat> changes;
        connect(&widget, &QuaternionWidget::valueChanged, [&](const Quat& v) { changes(v); });
        widget.findChild<QDoubleSpinBox*>("yaw")->setValue(90.0);
        QCOMPARE(changes.count, 1);
        QVERIFY(std::abs(changes.last[2] - std::sqrt(0.5)) < 1e-12);
        QVERIFY(std::abs(changes.last[3] - std::sqrt(0.5)) < 1e-12);
        QVERIFY(std::abs(widget.findChild<QDoubleSpinBox*>("z")->value() - std::sqrt(0.5)) < 1e-9);
    }

    void rawComponentsAreNormalised() {
        QuaternionWidget widget;
        Recorder<Quat> changes;
        connect(&widget, &QuaternionWidget::valueChanged, [&](const Quat& v) { changes(v); });
        widget.findChild<QDoubleSpinBox*>("x")->setValue(1.0);  // (1, 0, 0, 1) typed
        QCOMPARE(changes.count, 1);
        QVERIFY(std::abs(quatNorm(changes.last) - 1.0) < 1e-15);
        QVERIFY(std::abs(changes.last[0] - std::sqrt(0.5)) < 1e-15);
        QVERIFY(std::abs(widget.findChild<QDoubleSpinBox*>("x")->value() - std::sqrt(0.5)) < 1e-9);
        QVERIFY(std::abs(widget.euler().roll - radians(90.0)) < 1e-12);
    }

    void trackballDragRotatesAboutTheViewUpAxis() {
        QuaternionWidget widget;
        QVERIFY(test::showForTest(widget, {320, 440}));
        Recorder<Quat> changes;
        int finished = 0;
        connect(&widget, &QuaternionWidget::valueChanged, [&](const Quat& v) { changes(v); });
        connect(&widget, &QuaternionWidget::editingFinished, [&] { ++finished; });
        const QPointF centre = widget.trackballArea().center();
        test::drag(&widget, centre, centre + QPointF(40, 0), 2);
        QCOMPARE(changes.count, 2);
        QCOMPARE(finished, 1);
        const Quat q = widget.value();
        QVERIFY(std::abs(quatNorm(q) - 1.0) < 1e-15);
        const Vec3 axis = normalized(Vec3{q[0], q[1], q[2]});
        QVERIFY(dot(axis, widget.view().up()) > 0.999);  // right-hand turn about "up"
        QVERIFY(q[3] < 1.0 - 1e-6);
    }

    void setValueIsIgnoredWhileDragging() {
        QuaternionWidget widget;
        QVERIFY(test::showForTest(widget, {320, 440}));
        const QPointF centre = widget.trackballArea().center();
        QTest::mousePress(&widget, Qt::LeftButton, Qt::NoModifier, centre.toPoint());
        QTest::mouseMove(&widget, (centre + QPointF(0, -30)).toPoint());
        const Quat dragged = widget.value();
        widget.setValue({1.0, 0.0, 0.0, 0.0});
        QCOMPARE(widget.value(), dragged);
        QTest::mouseRelease(&widget, Qt::LeftButton, Qt::NoModifier,
                            (centre + QPointF(0, -30)).toPoint());
        widget.setValue({1.0, 0.0, 0.0, 0.0});
        QCOMPARE(widget.value(), (Quat{1.0, 0.0, 0.0, 0.0}));
    }

    void rendersTheGizmo() {
        QuaternionWidget widget;
        widget.setValue(fromEuler321({radians(30.0), radians(20.0), radians(10.0)}));
        QVERIFY(test::showForTest(widget, {320, 440}));
        const QImage image = test::saveScreenshot(widget, QStringLiteral("quaternion"));
        QVERIFY(test::distinctColours(image) > 50);
    }
};

LEME_WIDGET_TEST(QuaternionWidgetTest);
#include "test_quaternion_widget.moc"
