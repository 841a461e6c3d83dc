#include "core/device/SerialRobotSettings.h"
#include "core/device/SerialSensorSettings.h"
#include "core/device/SerialSettings.h"

#include <QTest>

using sc::core::device::SerialSettings;

/// @brief Serial line settings: defaults from the thesis, description, parity and stop-bit parsing.
class TestSerialSettings : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void defaults()
    {
        sc::core::device::SerialRobotSettings robot;
        robot.serial.portName = QStringLiteral("/dev/ttyS1");
        QCOMPARE(robot.serial.describe(),
                 QStringLiteral("/dev/ttyS1 9600 8N1")); // App. G: PC8250 port(COM2, 9600)
        sc::core::device::SerialSensorSettings sensor;
        QCOMPARE(sensor.serial.baudRate, 115200); // App. F4
        QVERIFY(robot.positionToleranceM > 7.6e-5 && robot.positionToleranceM < 7.7e-5); // ±0.003 in
    }

    void parity_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("ok");
        QTest::addColumn<int>("parity");
        QTest::addColumn<QString>("described");
        QTest::newRow("N") << "N" << true << int(QSerialPort::NoParity) << "p 9600 8N1";
        QTest::newRow("even") << "even" << true << int(QSerialPort::EvenParity) << "p 9600 8E1";
        QTest::newRow("o") << " o " << true << int(QSerialPort::OddParity) << "p 9600 8O1";
        QTest::newRow("space") << "Space" << true << int(QSerialPort::SpaceParity) << "p 9600 8S1";
        QTest::newRow("mark") << "M" << true << int(QSerialPort::MarkParity) << "p 9600 8M1";
        QTest::newRow("bad") << "x" << false << int(QSerialPort::NoParity) << "p 9600 8N1";
        QTest::newRow("empty") << "" << false << int(QSerialPort::NoParity) << "p 9600 8N1";
    }
    void parity()
    {
        QFETCH(QString, text);
        QFETCH(bool, ok);
        QFETCH(int, parity);
        QFETCH(QString, described);
        SerialSettings s;
        s.portName = QStringLiteral("p");
        QCOMPARE(SerialSettings::parseParity(text, s.parity), ok);
        QCOMPARE(int(s.parity), parity);
        QCOMPARE(s.describe(), described);
    }

    void stopBits_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("ok");
        QTest::addColumn<QString>("described");
        QTest::newRow("1") << "1" << true << "p 9600 8N1";
        QTest::newRow("1.5") << "1.5" << true << "p 9600 8N1.5";
        QTest::newRow("2") << "2" << true << "p 9600 8N2";
        QTest::newRow("3") << "3" << false << "p 9600 8N1";
        QTest::newRow("text") << "two" << false << "p 9600 8N1";
    }
    void stopBits()
    {
        QFETCH(QString, text);
        QFETCH(bool, ok);
        QFETCH(QString, described);
        SerialSettings s;
        s.portName = QStringLiteral("p");
        QCOMPARE(SerialSettings::parseStopBits(text, s.stopBits), ok);
        QCOMPARE(s.describe(), described);
    }
};

QTEST_GUILESS_MAIN(TestSerialSettings)
#include "tst_serialsettings.moc"
