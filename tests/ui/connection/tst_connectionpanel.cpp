// The connection panel offscreen without a cell: a typed pseudo-terminal path joins the port
// lists and the settings, serial settings are validated naming the field, the baud rate is
// checked against the stream rate, and jog and connect are disabled with a reason.
#include "ui/ConnectionPanel.h"

#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTest>

using namespace sc;
using core::session::CellSettings;
using ui::ConnectionPanel;

namespace {
template<typename T> T *child(QWidget &w, const char *name)
{
    return w.findChild<T *>(QString::fromLatin1(name));
}

void type(QComboBox *combo, const QString &text)
{
    combo->lineEdit()->setText(text);
    Q_EMIT combo->lineEdit()->editingFinished();
}
} // namespace

class TstConnectionPanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void disabledWithoutCell()
    {
        ConnectionPanel panel(ui::AppContext {});
        panel.show();
        QVERIFY(!panel.isConnected());
        QVERIFY(!child<QGroupBox>(panel, "jogGroup")->isEnabled());
        QVERIFY(!child<QPushButton>(panel, "jogPlusX")->isEnabled());
        QVERIFY(!child<QPushButton>(panel, "connectButton")->isEnabled());
        QVERIFY(!child<QPushButton>(panel, "disconnectButton")->isEnabled());
        QVERIFY(panel.jogDisabledReason().startsWith(QStringLiteral("No cell")));
        QCOMPARE(child<QLabel>(panel, "jogReason")->text(), panel.jogDisabledReason());
        QCOMPARE(child<QLabel>(panel, "linkState")->text(), QStringLiteral("no cell"));
    }

    void jogControlsAreTouchSizedAndLabelled()
    {
        ConnectionPanel panel(ui::AppContext {});
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        for (const char *name :
             {"jogPlusX", "jogMinusX", "jogPlusY", "jogMinusY", "jogPlusZ", "jogMinusZ", "jogPlusTheta",
              "jogMinusTheta", "gripperOpen", "gripperClose", "homeButton"})
            QVERIFY2(child<QPushButton>(panel, name)->height() >= 40, name);
        auto *steps = child<QSpinBox>(panel, "jogSteps");
        QVERIFY(steps->height() >= 40);
        QCOMPARE(child<QLabel>(panel, "jogStepsLabel")->buddy(), steps);
        QVERIFY(steps->text().contains(QStringLiteral("increment")));
    }

    void typedPathIsListed()
    {
        ConnectionPanel panel(ui::AppContext {});
        child<QRadioButton>(panel, "serialRadio")->setChecked(true);
        const QString robot = QStringLiteral("/tmp/splinecell-test-robot");
        const QString sensor = QStringLiteral("/tmp/splinecell-test-sensor");
        type(child<QComboBox>(panel, "robotPort"), robot);
        type(child<QComboBox>(panel, "sensorPort"), sensor);
        QVERIFY(panel.portChoices().contains(robot));
        QVERIFY(panel.portChoices().contains(sensor));
        QVERIFY(child<QComboBox>(panel, "sensorPort")->findText(robot) >= 0); // both lists
        panel.rescanPorts(); // typed paths survive a rescan
        QVERIFY(panel.portChoices().contains(robot));
        QCOMPARE(child<QComboBox>(panel, "robotPort")->currentText(), robot);

        child<QComboBox>(panel, "sensorMode")->setCurrentIndex(1);
        child<QComboBox>(panel, "sensorBaud")->setCurrentText(QStringLiteral("921600"));
        child<QComboBox>(panel, "robotParity")->setCurrentIndex(1);
        child<QComboBox>(panel, "robotStopBits")->setCurrentIndex(2);
        auto s = panel.validatedSettings();
        QVERIFY2(s.hasValue(), qPrintable(s ? QString() : s.error().toString()));
        QCOMPARE(s->kind, CellSettings::Kind::Serial);
        QCOMPARE(s->robot.serial.portName, robot);
        QCOMPARE(s->sensor.serial.portName, sensor);
        QCOMPARE(s->robot.serial.baudRate, 9600); // App. G default
        QCOMPARE(s->robot.serial.parity, QSerialPort::EvenParity);
        QCOMPARE(s->robot.serial.stopBits, QSerialPort::TwoStop);
        QCOMPARE(s->sensor.serial.baudRate, 921600);
        QCOMPARE(s->sensor.mode, core::device::SensorMode::Streaming);
    }

    void serialSettingsValidated()
    {
        ConnectionPanel panel(ui::AppContext {});
        QCOMPARE(panel.validatedSettings()->kind, CellSettings::Kind::Simulated);
        child<QRadioButton>(panel, "serialRadio")->setChecked(true);
        child<QComboBox>(panel, "robotPort")->setCurrentText(QString());
        auto noPort = panel.validatedSettings();
        QVERIFY(!noPort.hasValue());
        QCOMPARE(noPort.error().field, QStringLiteral("robot port"));
        child<QComboBox>(panel, "robotPort")->setCurrentText(QStringLiteral("/dev/pts/7"));
        child<QComboBox>(panel, "sensorPort")->setCurrentText(QStringLiteral("/dev/pts/7"));
        auto twice = panel.validatedSettings();
        QVERIFY(!twice.hasValue());
        QCOMPARE(twice.error().field, QStringLiteral("sensor port"));
        child<QComboBox>(panel, "sensorPort")->setCurrentText(QStringLiteral("/dev/pts/8"));
        child<QComboBox>(panel, "robotBaud")->setCurrentText(QStringLiteral("fast"));
        auto baud = panel.validatedSettings();
        QVERIFY(!baud.hasValue());
        QCOMPARE(baud.error().field, QStringLiteral("robot baud"));
    }

    void baudAgainstStreamRate()
    {
        ConnectionPanel panel(ui::AppContext {});
        child<QRadioButton>(panel, "serialRadio")->setChecked(true);
        child<QComboBox>(panel, "sensorMode")->setCurrentIndex(1); // stream
        child<QComboBox>(panel, "sensorBaud")->setCurrentText(QStringLiteral("115200"));
        child<QSpinBox>(panel, "sensorRate")->setValue(1000);
        // 18-byte frames of 8N1: 180 bits; 115200 baud carries 640 frames/s (PROTOCOLS.md).
        QCOMPARE(ConnectionPanel::bitsPerFrame(panel.settings()), 180);
        QVERIFY2(child<QLabel>(panel, "baudWarning")->text().contains(QStringLiteral("at most 640 frames/s")),
                 qPrintable(child<QLabel>(panel, "baudWarning")->text()));
        child<QComboBox>(panel, "sensorBaud")->setCurrentText(QStringLiteral("230400"));
        QVERIFY(child<QLabel>(panel, "baudWarning")->text().contains(QStringLiteral("up to 1280 frames/s")));
    }
};

QTEST_MAIN(TstConnectionPanel)
#include "tst_connectionpanel.moc"
