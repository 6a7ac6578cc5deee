// Every user-visible string is in the translations: lupdate over app/gui and views/ finds no text
// the committed .ts files lack, and every Portuguese entry is translated.

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

namespace {

struct TsContents {
    QSet<QString> sources;  // "context\x1fsource"
    QStringList untranslated;
};

TsContents readTs(const QString& fileName) {
    TsContents contents;
    QFile file(fileName);
    if (!file.open(QIODevice::ReadOnly)) return contents;
    QXmlStreamReader xml(&file);
    QString context;
    QString source;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement()) continue;
        if (xml.name() == QLatin1String("name")) context = xml.readElementText();
        if (xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
            contents.sources.insert(context + QChar(0x1f) + source);
        }
        if (xml.name() == QLatin1String("translation")) {
            const bool unfinished =
                xml.attributes().value(QLatin1String("type")) == QLatin1String("unfinished");
            if (unfinished || xml.readElementText().isEmpty()) {
                contents.untranslated << context + QStringLiteral(": ") + source;
            }
        }
    }
    return contents;
}

}  // namespace

class TranslationsTest : public QObject {
    Q_OBJECT
  private Q_SLOTS:
    void everyStringIsTranslated_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("pt_BR") << QStringLiteral("pt_BR");
    }

    void everyStringIsTranslated() {
        QFETCH(QString, language);
        const QDir source(QStringLiteral(LEME_SOURCE_DIR));
        const QString committed =
            source.filePath(QStringLiteral("translations/leme_%1.ts").arg(language));
        QTemporaryDir temporary;
        QVERIFY(temporary.isValid());
        const QString fresh = temporary.filePath(QStringLiteral("fresh.ts"));
        QProcess lupdate;
        lupdate.setProcessChannelMode(QProcess::MergedChannels);
        lupdate.start(
            QStringLiteral(LEME_LUPDATE),
            {QStringLiteral("-silent"), QStringLiteral("-locations"), QStringLiteral("none"),
             QStringLiteral("-I"), source.path(), source.filePath(QStringLiteral("app/gui")),
             source.filePath(QStringLiteral("views")), QStringLiteral("-ts"), fresh});
        QVERIFY(lupdate.waitForFinished(60000));
        QVERIFY2(lupdate.exitCode() == 0, lupdate.readAll().constData());

        const TsContents wanted = readTs(fresh);
        const TsContents have = readTs(committed);
        QVERIFY(!wanted.sources.isEmpty());
        QStringList missing;
        for (const QString& key : wanted.sources) {
            if (!have.sources.contains(key))
                missing << QString(key).replace(QChar(0x1f), QStringLiteral(": "));
        }
        missing.sort();
        QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("not in %1:\n").arg(committed) +
                                               missing.join(QLatin1Char('\n'))));
        QVERIFY2(have.untranslated.isEmpty(),
                 qPrintable(QStringLiteral("untranslated in %1:\n").arg(committed) +
                            have.untranslated.join(QLatin1Char('\n'))));
    }
};

QTEST_MAIN(TranslationsTest)
#include "test_gui_translations.moc"
