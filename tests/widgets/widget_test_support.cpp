#include "widget_test_support.h"

#include <QApplication>
#include <QDir>
#include <QSet>
#include <QWheelEvent>
#include <cstring>

namespace leme::widgets::test {

std::vector<RegisteredTest>& registeredTests() {
    static std::vector<RegisteredTest> tests;
    return tests;
}

bool showForTest(QWidget& widget, QSize size) {
    widget.resize(size);
    widget.show();
    return QTest::qWaitForWindowExposed(&widget);
}

void drag(QWidget* widget, QPointF from, QPointF to, int steps, Qt::MouseButton button) {
    QTest::mousePress(widget, button, Qt::NoModifier, from.toPoint());
    for (int i = 1; i <= steps; ++i) {
        const QPointF at = from + (to - from) * (static_cast<double>(i) / steps);
        QTest::mouseMove(widget, at.toPoint());
    }
    QTest::mouseRelease(widget, button, Qt::NoModifier, to.toPoint());
}

void turnWheel(QWidget* widget, QPointF position, int notches, Qt::KeyboardModifiers modifiers) {
    QWheelEvent wheel(position, widget->mapToGlobal(position), QPoint(), QPoint(0, 120 * notches),
                      Qt::NoButton, modifiers, Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &wheel);
}

QImage saveScreenshot(QWidget& widget, const QString& name) {
    const QImage image = widget.grab().toImage();
    QString directory = qEnvironmentVariable("LEME_WIDGET_SCREENSHOTS");
    if (directory.isEmpty()) directory = QDir::tempPath();
    image.save(QDir(directory).filePath(QStringLiteral("widgets-%1.png").arg(name)));
    return image;
}

int distinctColours(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

}  // namespace leme::widgets::test

// Runs every registered test class, or only those named on the command line before any
// Qt Test option ("test_widgets KnobWidgetTest -v2").
int main(int argc, char** argv) {
    QApplication application(argc, argv);
    QStringList selected;
    int firstOption = 1;
    while (firstOption < argc && argv[firstOption][0] != '-')
        selected << QString::fromLocal8Bit(argv[firstOption++]);
    std::vector<char*> testArguments{argv[0]};
    for (int i = firstOption; i < argc; ++i) testArguments.push_back(argv[i]);

    int failures = 0;
    int run = 0;
    for (const auto& test : leme::widgets::test::registeredTests()) {
        if (!selected.isEmpty() && !selected.contains(QString::fromLatin1(test.name))) continue;
        ++run;
        const std::unique_ptr<QObject> object = test.create();
        failures += QTest::qExec(object.get(), static_cast<int>(testArguments.size()),
                                 testArguments.data());
    }
    if (run == 0) {
        qCritical("no widget test named %s", qPrintable(selected.join(QStringLiteral(", "))));
        return 2;
    }
    return failures == 0 ? 0 : 1;
}
