// Element calibration CSV reader: every refusal names file, line and field (issue 3).
#include "calibration/ElementCsvReader.h"
#include "calibration/Units.h"

#include <QTest>

using namespace sc::calibration;

class TstElementCsvReader : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void readsAndConverts()
    {
        const QString text = QStringLiteral(
            "# comment\n\nload_kgf,element_1_V,element_2_V\n1,0.1,0.2\n2,0.2,0.4\n3,0.3,0.6\n");
        auto set = ElementCsvReader::parse(text, QStringLiteral("mem.csv"));
        QVERIFY2(set.hasValue(), qPrintable(set ? QString() : set.error().toString()));
        QCOMPARE(set->declaredLoadUnit, QStringLiteral("kgf"));
        QCOMPARE(set->elements.size(), std::size_t(2));
        QCOMPARE(set->elements[1].element, 2);
        QCOMPARE(set->elements[0].loadsN[1], 2.0 * units::kNewtonPerKgf);
        QCOMPARE(set->elements[1].volts[2], 0.6);
        QCOMPARE(set->elements[0].lines[0], 4);
    }

    void unitsDeclared_data()
    {
        QTest::addColumn<QString>("column");
        QTest::addColumn<double>("factor");
        QTest::newRow("N") << "load_N" << 1.0;
        QTest::newRow("kgf") << "load_kgf" << units::kNewtonPerKgf;
        QTest::newRow("lbf") << "load_lbf" << units::kNewtonPerLbf;
    }
    void unitsDeclared()
    {
        QFETCH(QString, column);
        QFETCH(double, factor);
        auto set = ElementCsvReader::parse(column + QStringLiteral(",element_3_V\n1,0.1\n2,0.2\n4,0.4\n"),
                                           QStringLiteral("u.csv"));
        QVERIFY(set.hasValue());
        QCOMPARE(set->elements[0].loadsN[2], 4.0 * factor);
    }

    void loadingAndUnloading()
    {
        const QString text
            = QStringLiteral("load_N,element_1_V,series\n0,0,loading\n10,1,loading\n20,2,loading\n"
                             "20,2,unloading\n10,1.05,unloading\n0,0.02,unloading\n");
        auto set = ElementCsvReader::parse(text, QStringLiteral("h.csv"));
        QVERIFY(set.hasValue());
        QCOMPARE(set->elements[0].size(), std::size_t(3));
        QCOMPARE(set->elements[0].unloadVolts.size(), std::size_t(3));
        QCOMPARE(set->elements[0].unloadVolts[1], 1.05);
    }

    void refuses_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("message");
        const QString h = QStringLiteral("load_kgf,element_1_V\n");
        QTest::newRow("non-number") << h + "1,0.1\n2,O.6304\n3,0.3\n"
                                    << 3 << "element_1_V"
                                    << "not a number";
        QTest::newRow("NaN") << h + "1,0.1\n2,nan\n3,0.3\n"
                             << 3 << "element_1_V"
                             << "NaN";
        QTest::newRow("inf") << h + "1,0.1\ninf,0.2\n3,0.3\n"
                             << 3 << "load_kgf"
                             << "infinity";
        // Finite as typed, but the fit squares the loads: 1e300 kgf made every figure NaN.
        QTest::newRow("load 1e300 kgf") << h + "1,0.1\n2,0.2\n1e300,0.3\n"
                                        << 4 << "load_kgf"
                                        << "beyond";
        QTest::newRow("3e8 kgf beyond, 1e8 kgf (9.8e8 N) not") << h + "1,0.1\n2,0.2\n1e8,0.3\n3e8,0.4\n"
                                                               << 5 << "load_kgf"
                                                               << "beyond";
        QTest::newRow("volts 1e300") << h + "1,0.1\n2,1e300\n3,0.3\n"
                                     << 3 << "element_1_V"
                                     << "beyond";
        QTest::newRow("missing cell") << h + "1,0.1\n2\n3,0.3\n"
                                      << 3 << "element_1_V"
                                      << "missing columns";
        QTest::newRow("empty cell") << h + "1,0.1\n2,\n3,0.3\n"
                                    << 3 << "element_1_V"
                                    << "missing value";
        QTest::newRow("no load column") << "element_1_V\n0.1\n0.2\n0.3\n"
                                        << 1 << "load"
                                        << "missing column load_";
        QTest::newRow("no element column") << "load_N\n1\n2\n3\n"
                                           << 1 << "element_<n>_V"
                                           << "missing column element";
        QTest::newRow("too few points") << h + "1,0.1\n2,0.2\n"
                                        << 1 << "element_1_V"
                                        << "at least 3";
        QTest::newRow("all loads equal") << h + "2,0.1\n2,0.2\n2,0.3\n"
                                         << 1 << "load_kgf"
                                         << "same";
        QTest::newRow("duplicate row") << h + "1,0.1\n2,0.2\n1,0.1\n3,0.3\n"
                                       << 4 << "load_kgf"
                                       << "duplicate";
        QTest::newRow("unknown unit") << "load_g,element_1_V\n1,0.1\n2,0.2\n3,0.3\n"
                                      << 1 << "load_g"
                                      << "unknown load unit";
        QTest::newRow("unknown column") << "load_N,element_1_V,temperature\n1,0.1,20\n"
                                        << 1 << "temperature"
                                        << "unknown column";
        QTest::newRow("element 7") << "load_N,element_7_V\n1,0.1\n"
                                   << 1 << "element_7_V"
                                   << "outside 1..6";
        QTest::newRow("duplicate column") << "load_N,element_1_V,element_1_V\n1,0.1,0.1\n"
                                          << 1 << "element_1_V"
                                          << "twice";
        QTest::newRow("bad series") << "load_N,element_1_V,series\n1,0.1,sideways\n"
                                    << 2 << "series"
                                    << "not a series";
        QTest::newRow("header only") << h << 1 << ""
                                     << "no data rows";
        QTest::newRow("empty") << "# nothing\n"
                               << 0 << ""
                               << "no header";
    }
    void refuses()
    {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, field);
        QFETCH(QString, message);
        auto set = ElementCsvReader::parse(text, QStringLiteral("bad.csv"));
        QVERIFY(!set.hasValue());
        const Error &e = set.error();
        QCOMPARE(e.file, QStringLiteral("bad.csv"));
        QCOMPARE(e.line, line);
        QCOMPARE(e.field, field);
        QVERIFY2(e.message.contains(message, Qt::CaseInsensitive), qPrintable(e.toString()));
        QVERIFY(e.toString().startsWith(QStringLiteral("bad.csv")));
    }

    void validateRefusesOutOfBounds()
    {
        ElementSeries s;
        s.element = 2;
        s.loadsN = {1.0, 2.0, 3.0};
        s.volts = {0.1, 0.2, 0.3};
        QVERIFY(ElementCsvReader::validate(s).hasValue());
        s.loadsN[1] = 2e9; // typed in the GUI
        auto e = ElementCsvReader::validate(s);
        QVERIFY(!e.hasValue());
        QCOMPARE(e.error().field, QStringLiteral("load"));
        s.loadsN[1] = 2.0;
        s.volts[2] = -5e3;
        e = ElementCsvReader::validate(s);
        QVERIFY(!e.hasValue());
        QCOMPARE(e.error().field, QStringLiteral("element_2_V"));
    }

    void badFixtureFilesOnDisk_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("message");
        QTest::newRow("ocr letter") << "bad_ocr_letter.csv"
                                    << "not a number";
        QTest::newRow("unknown unit") << "bad_unit.csv"
                                      << "unknown load unit";
        QTest::newRow("duplicate") << "bad_duplicate.csv"
                                   << "duplicate";
        QTest::newRow("missing file") << "does_not_exist.csv"
                                      << "cannot read";
    }
    void badFixtureFilesOnDisk()
    {
        QFETCH(QString, file);
        QFETCH(QString, message);
        const QString path = QStringLiteral(SPLINECELL_SOURCE_DIR "/tests/data/calibration/") + file;
        auto set = ElementCsvReader::readFile(path);
        QVERIFY(!set.hasValue());
        QCOMPARE(set.error().file, path);
        QVERIFY2(set.error().message.contains(message), qPrintable(set.error().toString()));
    }

    void severalFilesMerge()
    {
        const QString d = QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/");
        auto set = ElementCsvReader::readFiles({d + "table_VII_v2_elements_1_2.csv",
                                                d + "table_IX_v2_elements_3_4.csv",
                                                d + "table_XI_v2_elements_5_6.csv"});
        QVERIFY(set.hasValue());
        QCOMPARE(set->elements.size(), std::size_t(6));
        for (int e = 1; e <= 6; ++e)
            QCOMPARE(set->find(e)->size(), std::size_t(11));
        auto twice = ElementCsvReader::readFiles(
            {d + "table_VII_v2_elements_1_2.csv", d + "table_VI_v1_elements_1_2.csv"});
        QVERIFY(!twice.hasValue());
        QVERIFY(twice.error().message.contains(QStringLiteral("already")));
    }
};

QTEST_GUILESS_MAIN(TstElementCsvReader)
#include "tst_elementcsvreader.moc"
