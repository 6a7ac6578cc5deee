#include <QTest>

#include "widget_test_support.h"
#include "widgets/knob_widget.h"
#include "widgets/torque_pad_widget.h"
#include "widgets/widget_factory.h"

using namespace leme::widgets;

class WidgetFactoryTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void listsEveryBuiltinType() {
        const WidgetFactory factory = WidgetFactory::withBuiltinWidgets();
        QCOMPARE(factory.typeNames(),
                 (QStringList{"Vector3D", "Quaternion", "OrbitalElements", "Analemma", "Irradiance",
                              "Knob", "Slider", "Toggle", "TorquePad"}));
    }

    void listsTheWidgetsThatCanSteerAValue_data() {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("size");
        QTest::addColumn<QString>("dimension");
        QTest::addColumn<QStringList>("expected");
        auto row = [](const char* name, ValueKind kind, int size, const QString& dimension,
                      const QStringList& expected) {
            QTest::newRow(name) << static_cast<int>(kind) << size << dimension << expected;
        };
        row("sun position", ValueKind::Vector3, 3, "L", {"Vector3D", "Analemma"});
        row("sun direction", ValueKind::Vector3, 3, "1", {"Vector3D", "Analemma"});
        row("torque", ValueKind::Vector3, 3, "M L^2 T^-2", {"Vector3D", "TorquePad"});
        row("torque, spaced", ValueKind::Vector3, 3, " M  L^2 T^-2 ", {"Vector3D", "TorquePad"});
        row("velocity", ValueKind::Vector3, 3, "L T^-1", {"Vector3D"});
        row("array of 3", ValueKind::DoubleArray, 3, "L", {"Vector3D"});
        row("attitude", ValueKind::Quaternion, 4, "1", {"Quaternion"});
        row("attitude as array", ValueKind::DoubleArray, 4, "1", {"Quaternion"});
        row("elements", ValueKind::DoubleArray, 6, "", {"OrbitalElements"});
        row("distance", ValueKind::Double, 1, "L", {"Irradiance", "Knob", "Slider"});
        row("angle", ValueKind::Double, 1, "1", {"Knob", "Slider"});
        row("counter", ValueKind::Integer, 1, "1", {"Knob", "Slider"});
        row("flag", ValueKind::Bool, 1, "", {"Toggle"});
        row("array of 5", ValueKind::DoubleArray, 5, "1", {});
    }
    void listsTheWidgetsThatCanSteerAValue() {
        QFETCH(int, kind);
        QFETCH(int, size);
        QFETCH(QString, dimension);
        QFETCH(QStringList, expected);
        const WidgetFactory factory = WidgetFactory::withBuiltinWidgets();
        QCOMPARE(factory.typesFor({static_cast<ValueKind>(kind), size, dimension}), expected);
    }

    void explainsAnIncompatibility() {
        const WidgetFactory factory = WidgetFactory::withBuiltinWidgets();
        QString why;
        QVERIFY(!factory.isCompatible("TorquePad", {ValueKind::Vector3, 3, "L"}, &why));
        QVERIFY2(why.contains("M L^2 T^-2"), qPrintable(why));
        QVERIFY(!factory.isCompatible("Toggle", {ValueKind::Double, 1, "1"}, &why));
        QVERIFY2(why.contains("needs a bool"), qPrintable(why));
        QVERIFY(!factory.isCompatible("Quaternion", {ValueKind::DoubleArray, 3, "1"}, &why));
        QVERIFY2(why.contains("needs 4 elements"), qPrintable(why));
        QVERIFY(!factory.isCompatible("Teapot", {ValueKind::Bool, 1, ""}, &why));
        QVERIFY2(why.contains("no widget type"), qPrintable(why));
        QVERIFY(factory.isCompatible("Knob", {ValueKind::Double, 1, "1"}));
    }

    void createsWidgetsByName() {
        const WidgetFactory factory = WidgetFactory::withBuiltinWidgets();
        for (const QString& name : factory.typeNames()) {
            std::unique_ptr<QWidget> widget(factory.create(name));
            QVERIFY2(widget != nullptr, qPrintable(name));
        }
        std::unique_ptr<QWidget> knob(factory.create("Knob"));
        QVERIFY(qobject_cast<KnobWidget*>(knob.get()) != nullptr);
        std::unique_ptr<QWidget> pad(factory.create("TorquePad"));
        QVERIFY(qobject_cast<TorquePadWidget*>(pad.get()) != nullptr);
        QCOMPARE(factory.create("Teapot"), nullptr);
    }

    void acceptsTypesFromOutside() {
        WidgetFactory factory;
        factory.registerType({"Thermometer",
                              "Temperature bar",
                              {{ValueKind::Double, 1, {"Θ"}}},
                              [](QWidget* parent) { return new QWidget(parent); }});
        QCOMPARE(factory.typesFor({ValueKind::Double, 1, "Θ"}), QStringList{"Thermometer"});
        QCOMPARE(factory.typesFor({ValueKind::Double, 1, "L"}), QStringList{});
        factory.registerType(
            {"Thermometer", "Any number", {{ValueKind::Double, 1, {}}}, [](QWidget* parent) {
                 return new QWidget(parent);
             }});
        QCOMPARE(factory.typeNames(), QStringList{"Thermometer"});  // replaced, not duplicated
        QCOMPARE(factory.typesFor({ValueKind::Double, 1, "L"}), QStringList{"Thermometer"});
    }
};

LEME_WIDGET_TEST(WidgetFactoryTest);
#include "test_widget_factory.moc"
