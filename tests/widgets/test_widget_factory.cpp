#include <QDoubleSpinBox>
#include <QMetaProperty>
#include <QSignalSpy>
#include <QTest>
#include <memory>

#include "widget_test_support.h"
#include "widgets/knob_widget.h"
#include "widgets/orbital_elements_widget.h"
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

    // The steering contract of steering_value.h, which the application binds by: every built-in
    // type has it, so the linkage dialog can bind whatever the factory offers.
    void everyTypeDeclaresTheSteeringContract() {
        const WidgetFactory factory = WidgetFactory::withBuiltinWidgets();
        for (const QString& name : factory.typeNames()) {
            std::unique_ptr<QWidget> widget(factory.create(name));
            const QMetaObject* meta = widget->metaObject();
            const QMetaProperty value = meta->userProperty();
            QVERIFY2(value.isValid(), qPrintable(name));
            QCOMPARE(QLatin1String(value.name()), QLatin1String("steeringValue"));
            QVERIFY2(value.metaType() == QMetaType::fromType<QList<double>>(), qPrintable(name));
            QVERIFY2(value.isWritable() && value.hasNotifySignal(), qPrintable(name));
            const int dragging = meta->indexOfProperty(steering::kDraggingProperty);
            QVERIFY2(dragging >= 0, qPrintable(name));
            QCOMPARE(meta->property(dragging).read(widget.get()).toBool(), false);
            // Its length is one of the shapes it accepts (or its model's element count).
            const QList<double> shown = value.read(widget.get()).value<QList<double>>();
            const WidgetType* type = factory.type(name);
            bool fits = false;
            for (const ValueSignature& s : type->accepted) fits = fits || s.size == shown.size();
            QVERIFY2(fits, qPrintable(name));
            // A WRITE never emits.
            QSignalSpy notified(widget.get(), value.notifySignal());
            QList<double> other = shown;
            for (double& x : other) x = x == 0.0 ? 0.5 : -x;  // a toggle's 0 becomes 0.5: true
            QVERIFY(value.write(widget.get(), QVariant::fromValue(other)));
            QCOMPARE(notified.count(), 0);
            // A list of the wrong length is ignored.
            const QList<double> now = value.read(widget.get()).value<QList<double>>();
            QVERIFY(value.write(widget.get(), QVariant::fromValue(QList<double>(now.size() + 1))));
            QCOMPARE(value.read(widget.get()).value<QList<double>>(), now);
        }
    }

    void theUserChangeNotifiesTheSteeringValue() {
        OrbitalElementsWidget widget;
        QSignalSpy notified(&widget, &OrbitalElementsWidget::steeringValueChanged);
        widget.findChild<QDoubleSpinBox*>(QStringLiteral("inclination"))->setValue(45.0);
        QCOMPARE(notified.count(), 1);
        const QList<double> value = notified.front().front().value<QList<double>>();
        QCOMPARE(value.size(), 6);
        QCOMPARE(value[2], widget.value().inclination);
        QCOMPARE(value, widget.property("steeringValue").value<QList<double>>());
    }

    void orbitalElementsSteerAModel() {
        const WidgetFactory factory = WidgetFactory::withBuiltinWidgets();
        const ModelSignature model = factory.type("OrbitalElements")->model;
        QCOMPARE(model.elements.size(), 6);
        QCOMPARE(model.elements[0].names.front(), QStringLiteral("SemiMajorAxis"));
        QCOMPARE(model.elements[0].accepted.unitDimensions, QStringList{dimension::kLength});
        QCOMPARE(model.applyEntryPoints, QStringList{"UpdateStateVector"});
        QVERIFY(factory.type("Knob")->model.isEmpty());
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
