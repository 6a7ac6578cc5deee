// A readout label (widgets/readout_label.h) shows a new text without laying out its parents,
// unless the text is wider than every one before: then it grows, once. A QLabel beside it shows
// what it saves: each of its new texts asks the parent to lay out again.
#include <QEvent>
#include <QLabel>
#include <QTest>
#include <QVBoxLayout>

#include "tests/event_counter.h"
#include "widget_test_support.h"
#include "widgets/readout_label.h"

using namespace leme::widgets;

class ReadoutLabelTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void aNewTextThatFitsLaysNothingOut() {
        QWidget parent;
        auto* layout = new QVBoxLayout(&parent);
        auto* readout = new ReadoutLabel(&parent);
        auto* label = new QLabel(&parent);
        layout->addWidget(readout);
        layout->addWidget(label);
        readout->setReadout(QStringLiteral("(1.25, -3.5, 7) m"));
        label->setText(QStringLiteral("(1.25, -3.5, 7) m"));
        parent.show();
        QVERIFY(QTest::qWaitForWindowExposed(&parent));
        QCoreApplication::processEvents();
        const QSize first = readout->size();
        QCOMPARE(first, readout->sizeHint());

        leme::EventCounter requests(&parent, QEvent::LayoutRequest);
        readout->setReadout(QStringLiteral("(2, 1, 0) m"));  // narrower
        QCoreApplication::processEvents();
        QCOMPARE(requests.count(), 0);
        QCOMPARE(readout->size(), first);  // it never shrinks
        QCOMPARE(readout->text(), QStringLiteral("(2, 1, 0) m"));

        label->setText(QStringLiteral("(2, 1, 0) m"));
        QCoreApplication::processEvents();
        QVERIFY(requests.count() > 0);  // what a plain label costs
    }

    void aWiderTextGrowsTheLabelOnce() {
        QWidget parent;
        auto* layout = new QVBoxLayout(&parent);
        auto* readout = new ReadoutLabel(&parent);
        layout->addWidget(readout);
        readout->setReadout(QStringLiteral("t = 9.9 s"));
        parent.show();
        QVERIFY(QTest::qWaitForWindowExposed(&parent));
        QCoreApplication::processEvents();
        const int narrow = readout->width();

        leme::EventCounter requests(&parent, QEvent::LayoutRequest);
        readout->setReadout(QStringLiteral("t = 123456.7 s  |  2026-12-17 03:20:33.000 UTC"));
        QCoreApplication::processEvents();
        QVERIFY(readout->width() > narrow);
        QCOMPARE(readout->size(), readout->sizeHint());  // the whole text is shown
        QVERIFY(requests.count() > 0);
        const int grown = requests.count();
        readout->setReadout(QStringLiteral("t = 123456.8 s"));
        QCoreApplication::processEvents();
        QCOMPARE(requests.count(), grown);
    }

    void anotherFontFitsTheTextAgain() {
        ReadoutLabel readout;
        readout.setReadout(QStringLiteral("overruns: 12"));
        const QSize small = readout.size();
        QFont larger = readout.font();
        larger.setPointSizeF(larger.pointSizeF() * 2.0);
        readout.setFont(larger);
        QCOMPARE(readout.size(), readout.sizeHint());
        QVERIFY(readout.width() > small.width());
        // And back: the larger size is forgotten, the text fits the smaller font.
        larger.setPointSizeF(larger.pointSizeF() / 2.0);
        readout.setFont(larger);
        QCOMPARE(readout.size(), small);
    }
};

LEME_WIDGET_TEST(ReadoutLabelTest);
#include "test_readout_label.moc"
