#include "core/device/AdeptCommandParser.h"
#include "core/device/AdeptProtocol.h"
#include "core/device/AdeptResponseParser.h"

#include <QTest>
#include <QtMath>

using namespace sc::core;
using device::AdeptCommand;
using device::AdeptProtocol;
using device::AdeptResponseParser;

/// @brief The Adept controller protocol (App. G `ARUNrob.cpp`): encodings, units, parsers.
class TestAdeptProtocol : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void commandBytes_data()
    {
        QTest::addColumn<int>("command");
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("where") << int(AdeptCommand::Where) << QByteArray("\x01", 1);
        QTest::newRow("close") << int(AdeptCommand::CloseGripper) << QByteArray("\x03", 1);
        QTest::newRow("open") << int(AdeptCommand::OpenGripper) << QByteArray("\x04", 1);
        QTest::newRow("home") << int(AdeptCommand::Home) << QByteArray("\x05", 1);
    }
    void commandBytes()
    {
        QFETCH(int, command);
        QFETCH(QByteArray, bytes);
        QCOMPARE(AdeptProtocol::encodeCommand(static_cast<AdeptCommand>(command)), bytes);
        QCOMPARE(AdeptProtocol::commandFromByte(static_cast<std::uint8_t>(bytes[0])),
                 std::optional<AdeptCommand>(static_cast<AdeptCommand>(command)));
    }

    void moveEncoding_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("z");
        QTest::addColumn<double>("thetaDeg");
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("thesis FIRST.CPP start")
            << 0.100 << 0.020 << 0.0 << 0.0
            << QByteArray("\x02"
                          "100.000000\r\n20.000000\r\n0.000000\r\n0.000000\r\n");
        QTest::newRow("negative and fractional")
            << 0.4005 << -0.0125 << -0.0004 << -1.0
            << QByteArray("\x02"
                          "400.500000\r\n-12.500000\r\n-0.400000\r\n-1.000000\r\n");
        QTest::newRow("no negative zero") << -1e-12 << 0.0 << 0.0 << -1e-9
                                          << QByteArray("\x02"
                                                        "0.000000\r\n0.000000\r\n0.000000\r\n0.000000\r\n");
    }
    void moveEncoding()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        QFETCH(double, thetaDeg);
        QFETCH(QByteArray, bytes);
        QCOMPARE(AdeptProtocol::encodeMove({x, y, z, qDegreesToRadians(thetaDeg)}), bytes);
    }

    void unitsRoundTrip()
    {
        const cell::Pose p {0.4123, -0.0567, 0.0891, qDegreesToRadians(12.5)};
        const auto f = AdeptProtocol::toController(p);
        QCOMPARE(f[0], 412.3);
        QCOMPARE(f[3], 12.5);
        const auto back = AdeptProtocol::fromController(f);
        QVERIFY(qAbs(back.x - p.x) < 1e-12 && qAbs(back.theta - p.theta) < 1e-12);
    }

    void whereAnswer()
    {
        const QByteArray a = AdeptProtocol::encodeWhereAnswer({0.4, 0.2, 0.1, qDegreesToRadians(90.0)});
        QCOMPARE(a, QByteArray("400.0000\r\n200.0000\r\n100.0000\r\n90.0000\r\n"));
    }

    void responseParser_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("status"); // 0 need more, 1 complete, 2 failed
        QTest::addColumn<QString>("errorContains");
        QTest::newRow("good") << QByteArray("1.5\r\n-2\r\n3e1\r\n 45.25 \r\n") << 1 << QString();
        QTest::newRow("partial") << QByteArray("1.5\r\n-2\r\n3") << 0 << QString();
        QTest::newRow("partial after CR") << QByteArray("1.5\r") << 0 << QString();
        QTest::newRow("letters") << QByteArray("1.5\r\nabc\r\n") << 2
                                 << QString("cannot be part of a number");
        QTest::newRow("binary junk") << QByteArray("\xff\xfe", 2) << 2 << QString("0xff");
        QTest::newRow("two fields on a line") << QByteArray("1.5 2.5\r\n") << 2 << QString("2 fields");
        QTest::newRow("empty line") << QByteArray("\r\n") << 2 << QString("empty line");
        QTest::newRow("not a number") << QByteArray("1.2.3\r\n") << 2 << QString("not a number");
        QTest::newRow("sign only") << QByteArray("-\r\n") << 2 << QString("not a number");
        QTest::newRow("CR without LF") << QByteArray("1.5\r2\r\n") << 2 << QString("CR not followed by LF");
        QTest::newRow("LF without CR") << QByteArray("1.5\n") << 2 << QString("LF without CR");
        QTest::newRow("overlong") << QByteArray(40, '1') << 2 << QString("longer than 32");
        QTest::newRow("extra field") << QByteArray("1\r\n2\r\n3\r\n4\r\n5\r\n") << 2
                                     << QString("wrong field count");
    }
    void responseParser()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(int, status);
        QFETCH(QString, errorContains);
        AdeptResponseParser parser;
        parser.reset();
        QCOMPARE(int(parser.feed(bytes)), status);
        if (status == 2)
            QVERIFY2(parser.error().message.contains(errorContains), qPrintable(parser.error().message));
        if (status == 1) {
            QCOMPARE(parser.fields()[0], 1.5);
            QCOMPARE(parser.fields()[1], -2.0);
            QCOMPARE(parser.fields()[2], 30.0);
            QCOMPARE(parser.fields()[3], 45.25);
        }
    }

    void responseParserBytewise()
    {
        const QByteArray a = AdeptProtocol::encodeWhereAnswer({0.4, -0.2, 0.1, 0.5});
        AdeptResponseParser parser;
        for (int i = 0; i < a.size(); ++i) {
            const auto s = parser.feed(a.mid(i, 1));
            QCOMPARE(s,
                     i + 1 == a.size() ? AdeptResponseParser::Status::Complete
                                       : AdeptResponseParser::Status::NeedMore);
        }
        const auto pose = AdeptProtocol::fromController(parser.fields());
        QVERIFY(qAbs(pose.y + 0.2) < 1e-9);
        QVERIFY(qAbs(pose.theta - 0.5) < 1e-6);
    }

    void commandParser()
    {
        device::AdeptCommandParser parser;
        const QByteArray stream = AdeptProtocol::encodeCommand(AdeptCommand::Where)
            + AdeptProtocol::encodeMove({0.4, 0.01, -0.002, qDegreesToRadians(3.0)}) + QByteArray("\x41")
            + AdeptProtocol::encodeCommand(AdeptCommand::Home);
        std::vector<device::AdeptCommandParser::Event> events;
        for (char c : stream) // byte by byte: the pty delivers arbitrary pieces
            for (auto &e : parser.feed(QByteArrayView(&c, 1)))
                events.push_back(e);
        QCOMPARE(events.size(), std::size_t(4));
        QCOMPARE(events[0].request->command, AdeptCommand::Where);
        QCOMPARE(events[1].request->command, AdeptCommand::Move);
        QCOMPARE(events[1].request->fields[0], 400.0);
        QCOMPARE(events[1].request->fields[3], 3.0);
        QVERIFY(events[2].error && events[2].error->message.contains("invalid command byte 'A'"));
        QCOMPARE(events[3].request->command, AdeptCommand::Home);
    }

    void commandParserBadMove()
    {
        device::AdeptCommandParser parser;
        auto events = parser.feed(QByteArray("\x02"
                                             "1.0\r\nxyz\r\n3\r\n4\r\n\x01"));
        QCOMPARE(events.size(), std::size_t(2));
        QVERIFY(events[0].error && events[0].error->message.startsWith("move:"));
        QVERIFY(events[0].error->message.contains("move ignored"));
        QCOMPARE(events[0].error->field, QString("Y"));
        QCOMPARE(events[1].request->command, AdeptCommand::Where);
    }
};

QTEST_GUILESS_MAIN(TestAdeptProtocol)
#include "tst_adeptprotocol.moc"
