#include "core/device/FaultSpec.h"

#include <QTest>

using sc::core::device::FaultSpec;

/// @brief The `--fault` grammar: what parses, into what, and the errors for what does not.
class TestFaultSpec : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void good_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("link");
        QTest::addColumn<QString>("hitUnits"); // units 1..12 hit, as a string of 0/1
        QTest::addColumn<int>("bytes");
        QTest::addColumn<int>("ms");
        QTest::newRow("drop after 2 count 3") << "drop:robot:after=2,count=3" << int(FaultSpec::Kind::Drop)
                                              << int(FaultSpec::Link::Robot) << "001110000000" << -1 << -1;
        QTest::newRow("garbage every 4") << "garbage:sensor:every=4" << int(FaultSpec::Kind::Garbage)
                                         << int(FaultSpec::Link::Sensor) << "000100010001" << -1 << -1;
        QTest::newRow("every 5 count 2 bytes")
            << "drop:sensor:every=5,count=2,bytes=3" << int(FaultSpec::Kind::Drop)
            << int(FaultSpec::Link::Sensor) << "000011000110" << 3 << -1;
        QTest::newRow("stall at 3") << " stall : robot : at=3 , ms=3000 " << int(FaultSpec::Kind::Stall)
                                    << int(FaultSpec::Link::Robot) << "001000000000" << -1 << 3000;
        QTest::newRow("disconnect with return")
            << "disconnect:sensor:at=12,ms=500" << int(FaultSpec::Kind::Disconnect)
            << int(FaultSpec::Link::Sensor) << "000000000001" << -1 << 500;
        QTest::newRow("corrupt") << "corrupt:sensor:at=1" << int(FaultSpec::Kind::Corrupt)
                                 << int(FaultSpec::Link::Sensor) << "100000000000" << -1 << -1;
        QTest::newRow("duplicate") << "duplicate:sensor:at=2,count=2" << int(FaultSpec::Kind::Duplicate)
                                   << int(FaultSpec::Link::Sensor) << "011000000000" << -1 << -1;
        QTest::newRow("no trigger (on command)") << "disconnect:robot" << int(FaultSpec::Kind::Disconnect)
                                                 << int(FaultSpec::Link::Robot) << "000000000000" << -1 << -1;
    }
    void good()
    {
        QFETCH(QString, text);
        QFETCH(int, kind);
        QFETCH(int, link);
        QFETCH(QString, hitUnits);
        QFETCH(int, bytes);
        QFETCH(int, ms);
        auto spec = FaultSpec::parse(text);
        QVERIFY2(spec, qPrintable(spec ? QString() : spec.error().toString()));
        QCOMPARE(int(spec->kind), kind);
        QCOMPARE(int(spec->link), link);
        QCOMPARE(spec->bytes, bytes);
        QCOMPARE(spec->ms, ms);
        QString hits;
        for (std::uint64_t u = 1; u <= 12; ++u)
            hits += spec->hits(u) ? QLatin1Char('1') : QLatin1Char('0');
        QCOMPARE(hits, hitUnits);
    }

    void bad_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("contains");
        QTest::newRow("empty") << ""
                               << ""
                               << "expected KIND:LINK";
        QTest::newRow("no link") << "drop"
                                 << ""
                                 << "expected KIND:LINK";
        QTest::newRow("too many parts") << "drop:robot:at=1:x"
                                        << ""
                                        << "expected KIND:LINK";
        QTest::newRow("unknown kind") << "explode:robot"
                                      << "kind"
                                      << "unknown kind 'explode'";
        QTest::newRow("unknown link") << "drop:camera"
                                      << "link"
                                      << "unknown link 'camera'";
        QTest::newRow("duplicate robot") << "duplicate:robot:at=1"
                                         << "kind"
                                         << "sensor only";
        QTest::newRow("no equals") << "drop:robot:at"
                                   << "at"
                                   << "expected NAME=N";
        QTest::newRow("not a number") << "drop:robot:at=abc"
                                      << "at"
                                      << "positive integer, got 'abc'";
        QTest::newRow("zero") << "drop:robot:count=0"
                              << "count"
                              << "positive integer, got '0'";
        QTest::newRow("negative") << "drop:robot:at=-3"
                                  << "at"
                                  << "positive integer";
        QTest::newRow("two triggers") << "drop:robot:at=1,every=5"
                                      << "every"
                                      << "only one of at, after, every";
        QTest::newRow("unknown param") << "drop:robot:at=1,speed=2"
                                       << "speed"
                                       << "unknown parameter 'speed'";
        QTest::newRow("bytes on stall") << "stall:robot:at=1,ms=5,bytes=2"
                                        << "bytes"
                                        << "drop and garbage only";
        QTest::newRow("ms on drop") << "drop:robot:at=1,ms=5"
                                    << "ms"
                                    << "stall and disconnect only";
        QTest::newRow("stall without ms") << "stall:sensor:at=1"
                                          << "ms"
                                          << "stall needs ms=N";
        QTest::newRow("count >= every") << "drop:sensor:every=3,count=3"
                                        << "count"
                                        << "smaller than every=3";
        QTest::newRow("huge ms") << "stall:robot:at=1,ms=99999999999"
                                 << "ms"
                                 << "too large";
    }
    void bad()
    {
        QFETCH(QString, text);
        QFETCH(QString, field);
        QFETCH(QString, contains);
        auto spec = FaultSpec::parse(text);
        QVERIFY(!spec);
        QCOMPARE(spec.error().field, field);
        QCOMPARE(spec.error().file, QString("--fault"));
        QVERIFY2(spec.error().message.contains(contains), qPrintable(spec.error().message));
    }

    void list()
    {
        auto all = FaultSpec::parseList(
            "drop:robot:after=20,count=5; garbage:sensor:every=100 ;;stall:robot:at=30,ms=3000");
        QVERIFY(all);
        QCOMPARE(all->size(), std::size_t(3));
        QCOMPARE(all->at(2).ms, 3000);
        auto broken = FaultSpec::parseList("drop:robot:at=1;stall:robot:at=2");
        QVERIFY(!broken);
        QCOMPARE(broken.error().line, 2);
        QVERIFY(broken.error().toString().startsWith("--fault:2: field 'ms'"));
    }
};

QTEST_GUILESS_MAIN(TestFaultSpec)
#include "tst_faultspec.moc"
