#include "calibration/JsonFile.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using sc::calibration::JsonFile;

/// @brief The one JSON-file reader of calibration documents, geometries and tuning profiles:
/// errors name the file and the line.
class TestJsonFile : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &bytes)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            return {};
        f.write(bytes);
        return path;
    }

private Q_SLOTS:
    void readsAnObject()
    {
        const QString path = write(QStringLiteral("ok.json"), "{\n  \"format\": \"x\",\n  \"n\": 3\n}\n");
        auto o = JsonFile::readObject(path);
        QVERIFY2(o.hasValue(), o ? "" : qPrintable(o.error().toString()));
        QCOMPARE(o->value(QStringLiteral("n")).toInt(), 3);
    }

    void missingFileNamesTheFile()
    {
        const QString path = m_dir.filePath(QStringLiteral("absent.json"));
        auto o = JsonFile::readObject(path);
        QVERIFY(!o.hasValue());
        QCOMPARE(o.error().file, path);
        QVERIFY(o.error().message.startsWith(QStringLiteral("cannot be read: ")));
    }

    void parseErrorNamesFileAndLine_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("line");
        QTest::newRow("missing comma, line 3") << QByteArray("{\n  \"a\": 1\n  \"b\": 2\n}\n") << 3;
        QTest::newRow("truncated, line 2") << QByteArray("{\n  \"a\": [1, 2") << 2;
        QTest::newRow("garbage, line 1") << QByteArray("not json at all") << 1;
        QTest::newRow("empty file") << QByteArray() << 1;
    }
    void parseErrorNamesFileAndLine()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(int, line);
        const QString path = write(QStringLiteral("bad.json"), bytes);
        auto o = JsonFile::readObject(path);
        QVERIFY(!o.hasValue());
        QCOMPARE(o.error().file, path);
        QCOMPARE(o.error().line, line);
        QVERIFY2(o.error().message.startsWith(QStringLiteral("is not valid JSON (")),
                 qPrintable(o.error().message));
        QVERIFY(o.error().message.contains(QStringLiteral("at offset")));
        QVERIFY(o.error().toString().startsWith(path + QLatin1Char(':') + QString::number(line) + ": "));
    }

    void notAnObjectNamesWhereTheValueStarts()
    {
        auto o = JsonFile::parseObject("\n\n  [1, 2, 3]\n", QStringLiteral("list.json"));
        QVERIFY(!o.hasValue());
        QCOMPARE(o.error().message, QStringLiteral("must hold one JSON object"));
        QCOMPARE(o.error().file, QStringLiteral("list.json"));
        QCOMPARE(o.error().line, 3);
    }

    void lineAt_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<qsizetype>("offset");
        QTest::addColumn<int>("line");
        QTest::newRow("start") << QByteArray("a\nb\nc") << qsizetype(0) << 1;
        QTest::newRow("on the first newline") << QByteArray("a\nb\nc") << qsizetype(1) << 1;
        QTest::newRow("after it") << QByteArray("a\nb\nc") << qsizetype(2) << 2;
        QTest::newRow("last line") << QByteArray("a\nb\nc") << qsizetype(4) << 3;
        QTest::newRow("past the end") << QByteArray("a\nb\nc") << qsizetype(99) << 3;
        QTest::newRow("negative") << QByteArray("a\nb") << qsizetype(-5) << 1;
    }
    void lineAt()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(qsizetype, offset);
        QFETCH(int, line);
        QCOMPARE(JsonFile::lineAt(bytes, offset), line);
    }
};

QTEST_GUILESS_MAIN(TestJsonFile)
#include "tst_jsonfile.moc"
