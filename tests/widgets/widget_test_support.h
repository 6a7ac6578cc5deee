#pragma once

// Shared pieces of the widget tests: a registry so one program runs every widget's test class
// (or one, by name), a signal recorder, gesture helpers and screenshot checks.

#include <QImage>
#include <QObject>
#include <QPoint>
#include <QString>
#include <QTest>
#include <QWidget>
#include <functional>
#include <memory>
#include <vector>

namespace leme::widgets::test {

struct RegisteredTest {
    const char* name;
    std::function<std::unique_ptr<QObject>()> create;
};

std::vector<RegisteredTest>& registeredTests();

struct TestRegistrar {
    TestRegistrar(const char* name, std::function<std::unique_ptr<QObject>()> create) {
        registeredTests().push_back({name, std::move(create)});
    }
};

#define LEME_WIDGET_TEST(TestClass)                                          \
    static const ::leme::widgets::test::TestRegistrar registrar##TestClass { \
#TestClass, [] { return std::unique_ptr<QObject>(new TestClass); }   \
    }

/// Counts a signal's emissions and keeps the last value.
template <typename T>
struct Recorder {
    int count = 0;
    T last{};
    void operator()(const T& value) {
        ++count;
        last = value;
    }
};

/// Shows the widget at a fixed size and waits until it is laid out and exposed.
bool showForTest(QWidget& widget, QSize size);

/// Press at `from`, move in `steps` even steps to `to`, release there.
void drag(QWidget* widget, QPointF from, QPointF to, int steps = 1,
          Qt::MouseButton button = Qt::LeftButton);

/// Sends a wheel turn of `notches` (120 eighths of a degree each) at `position`.
void turnWheel(QWidget* widget, QPointF position, int notches,
               Qt::KeyboardModifiers modifiers = Qt::NoModifier);

/// Grabs the widget, saves it as widgets-<name>.png in $LEME_WIDGET_SCREENSHOTS (default /tmp),
/// and returns the image.
QImage saveScreenshot(QWidget& widget, const QString& name);

/// How many distinct colours an image has (a blank grab has one).
int distinctColours(const QImage& image);

}  // namespace leme::widgets::test
