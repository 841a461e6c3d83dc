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

    void lineOfField_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("field");
        QTest::addColumn<int>("line"); // 0: unknown
        const QByteArray geometry = "{\n"
                                    "  \"format\": \"g\",\n"
                                    "  \"L\": 1,\n"
                                    "  \"parameters\": {\n"
                                    "    \"R\": 38, \"L\": 40,\n"
                                    "    \"note\": \"a \\\"quoted\\\" {brace} [and] L: 3\",\n"
                                    "    \"rod_angle_deg\": 60\n"
                                    "  },\n"
                                    "  \"rods\": [\n"
                                    "    {\"top\": [1, 2, 3]},\n"
                                    "    {\"top\": [4, 5, 6]},\n"
                                    "    {\n"
                                    "      \"top\": [7, 8, 9]}\n"
                                    "  ],\n"
                                    "  \"weights\": [1,\n"
                                    "    0.9,\n"
                                    "    0.8]\n"
                                    "}\n";
        QTest::newRow("top-level key") << geometry << "format" << 2;
        QTest::newRow("top-level L, not the nested one") << geometry << "L" << 3;
        QTest::newRow("nested L, not the top-level one") << geometry << "parameters.L" << 5;
        QTest::newRow("after a string with quotes and brackets")
            << geometry << "parameters.rod_angle_deg" << 7;
        QTest::newRow("array of objects") << geometry << "rods[2].top" << 13;
        QTest::newRow("array element") << geometry << "rods[1]" << 11;
        QTest::newRow("number in an array") << geometry << "weights[2]" << 17;
        QTest::newRow("number in an array, first line") << geometry << "weights[0]" << 15;
        QTest::newRow("element of a one-line array") << geometry << "rods[0].top[2]" << 10;
        QTest::newRow("missing key") << geometry << "parameters.H" << 0;
        QTest::newRow("index beyond the array") << geometry << "rods[3]" << 0;
        QTest::newRow("no index given") << geometry << "rods[].top" << 0;
        QTest::newRow("no field") << geometry << "" << 0;
        QTest::newRow("duplicate key: ambiguous") << QByteArray("{\n\"a\": 1,\n\"a\": 2\n}") << "a" << 0;
        QTest::newRow("dotted key and nested path: ambiguous")
            << QByteArray("{\n\"a.b\": 1,\n\"a\": {\n\"b\": 2}}") << "a.b" << 0;
        QTest::newRow("escaped key") << QByteArray("{\n\n\"\\u0041x\": 1}") << "Ax" << 3;
        QTest::newRow("not JSON") << QByteArray("{\n\"a\": ") << "a" << 0;
        QTest::newRow("CRLF lines") << QByteArray("{\r\n\"a\": 1,\r\n\"b\": 2\r\n}") << "b" << 3;
    }
    void lineOfField()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, field);
        QFETCH(int, line);
        QCOMPARE(JsonFile::lineOfField(bytes, field), line);
    }

    void readGivesAFieldErrorItsLine()
    {
        const QString path = write(QStringLiteral("n.json"), "{\n  \"a\": 1,\n  \"n\": \"x\"\n}\n");
        const auto parse = [](const QJsonObject &o, const QString &source) -> sc::calibration::Expected<int> {
            if (!o.value(QStringLiteral("n")).isDouble())
                return sc::calibration::makeError(QStringLiteral("must be a number"), source, 0,
                                                  QStringLiteral("n"));
            return o.value(QStringLiteral("n")).toInt();
        };
        auto n = JsonFile::read(path, parse);
        QVERIFY(!n.hasValue());
        QCOMPARE(n.error().line, 3);
        QCOMPARE(n.error().toString(), path + QStringLiteral(":3: field 'n': must be a number"));
    }

    void parseErrorGivesTheColumn()
    {
        // QJsonParseError's offset is just past the quote of "b" (the first character of line 3
        // that cannot follow 1): column 4.
        auto o = JsonFile::parseObject("{\n  \"a\": 1\n  \"b\": 2\n}\n", QStringLiteral("c.json"));
        QVERIFY(!o.hasValue());
        QCOMPARE(o.error().line, 3);
        QVERIFY2(o.error().message.contains(QStringLiteral("column 4")), qPrintable(o.error().message));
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
