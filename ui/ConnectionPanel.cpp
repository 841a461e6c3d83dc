#include "ui/ConnectionPanel.h"

#include "calibration/Units.h"
#include "core/device/DaqProtocol.h"
#include "core/device/PortEnumerator.h"
#include "core/session/CellSession.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTime>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace sc::ui {

using calibration::Expected;
using calibration::makeError;
using core::learning::Move;
using core::learning::MoveKind;
using core::session::CellSettings;

namespace {

constexpr int kTouchPx = 44; ///< jog controls: a fingertip's height
const QStringList kBaudRates {QStringLiteral("9600"),   QStringLiteral("19200"),  QStringLiteral("38400"),
                              QStringLiteral("57600"),  QStringLiteral("115200"), QStringLiteral("230400"),
                              QStringLiteral("460800"), QStringLiteral("921600")};

QComboBox *makeCombo(QWidget *parent, const char *name)
{
    auto *c = new QComboBox(parent);
    c->setObjectName(QString::fromLatin1(name));
    return c;
}

void fillParity(QComboBox *c)
{
    c->addItem(QStringLiteral("none (N)"), int(QSerialPort::NoParity));
    c->addItem(QStringLiteral("even (E)"), int(QSerialPort::EvenParity));
    c->addItem(QStringLiteral("odd (O)"), int(QSerialPort::OddParity));
    c->addItem(QStringLiteral("space (S)"), int(QSerialPort::SpaceParity));
    c->addItem(QStringLiteral("mark (M)"), int(QSerialPort::MarkParity));
}

void fillStopBits(QComboBox *c)
{
    c->addItem(QStringLiteral("1"), int(QSerialPort::OneStop));
    c->addItem(QStringLiteral("1.5"), int(QSerialPort::OneAndHalfStop));
    c->addItem(QStringLiteral("2"), int(QSerialPort::TwoStop));
}

void fillBaud(QComboBox *c, qint32 value)
{
    c->setEditable(true);
    c->addItems(kBaudRates);
    c->setCurrentText(QString::number(value));
}

void fillSerial(core::device::SerialSettings &s, const QComboBox *port, const QComboBox *baud,
                const QComboBox *parity, const QComboBox *stopBits)
{
    s.portName = port->currentText().trimmed();
    bool ok = false;
    const int b = baud->currentText().trimmed().toInt(&ok);
    s.baudRate = ok ? b : 0;
    s.parity = static_cast<QSerialPort::Parity>(parity->currentData().toInt());
    s.stopBits = static_cast<QSerialPort::StopBits>(stopBits->currentData().toInt());
}

} // namespace

ConnectionPanel::ConnectionPanel(const AppContext &context, QWidget *parent)
    : Panel(parent)
    , m_context(context)
{
    setObjectName(panelId());
    build();
    if (m_context.cell) {
        m_connected = m_context.cell->state() != core::session::CellState::Disconnected;
        connectCell();
    }
    rescanPorts();
    refreshEnabled();
}

void ConnectionPanel::build()
{
    const core::device::SerialRobotSettings robotDefaults;
    const core::device::SerialSensorSettings sensorDefaults;

    m_settingsGroup = new QGroupBox(tr("Cell"), this);
    m_settingsGroup->setObjectName(QStringLiteral("settingsGroup"));
    auto *kindRow = new QHBoxLayout;
    m_simulated = new QRadioButton(tr("Simulated cell"), m_settingsGroup);
    m_simulated->setObjectName(QStringLiteral("simulatedRadio"));
    m_serial = new QRadioButton(tr("Serial ports (Adept controller and sensor DAQ)"), m_settingsGroup);
    m_serial->setObjectName(QStringLiteral("serialRadio"));
    m_simulated->setChecked(true);
    kindRow->addWidget(m_simulated);
    kindRow->addWidget(m_serial);
    kindRow->addStretch(1);
    m_rescan = new QPushButton(tr("Rescan ports"), m_settingsGroup);
    m_rescan->setObjectName(QStringLiteral("rescanButton"));
    connect(m_rescan, &QPushButton::clicked, this, &ConnectionPanel::rescanPorts);
    kindRow->addWidget(m_rescan);

    auto makePort = [this](QWidget *parent, const char *name) {
        auto *c = makeCombo(parent, name);
        c->setEditable(true);
        c->setInsertPolicy(QComboBox::NoInsert); // typed paths are added by addTypedPort()
        c->lineEdit()->setPlaceholderText(tr("/dev/ttyUSB0 or a pseudo-terminal path"));
        c->setMinimumContentsLength(24);
        connect(c->lineEdit(), &QLineEdit::editingFinished, this, [this, c] {
            const QString path = c->currentText().trimmed();
            if (!path.isEmpty() && c->findText(path) < 0)
                addTypedPort(path);
        });
        return c;
    };

    m_robotGroup = new QGroupBox(tr("Robot controller (App. G)"), m_settingsGroup);
    auto *robotForm = new QFormLayout(m_robotGroup);
    m_robotPort = makePort(m_robotGroup, "robotPort");
    m_robotBaud = makeCombo(m_robotGroup, "robotBaud");
    fillBaud(m_robotBaud, robotDefaults.serial.baudRate);
    m_robotParity = makeCombo(m_robotGroup, "robotParity");
    fillParity(m_robotParity);
    m_robotStopBits = makeCombo(m_robotGroup, "robotStopBits");
    fillStopBits(m_robotStopBits);
    robotForm->addRow(tr("Port:"), m_robotPort);
    robotForm->addRow(tr("Baud:"), m_robotBaud);
    robotForm->addRow(tr("Parity:"), m_robotParity);
    robotForm->addRow(tr("Stop bits:"), m_robotStopBits);

    m_sensorGroup = new QGroupBox(tr("Sensor DAQ (App. B4, F4)"), m_settingsGroup);
    auto *sensorForm = new QFormLayout(m_sensorGroup);
    m_sensorPort = makePort(m_sensorGroup, "sensorPort");
    m_sensorBaud = makeCombo(m_sensorGroup, "sensorBaud");
    fillBaud(m_sensorBaud, sensorDefaults.serial.baudRate);
    m_sensorParity = makeCombo(m_sensorGroup, "sensorParity");
    fillParity(m_sensorParity);
    m_sensorStopBits = makeCombo(m_sensorGroup, "sensorStopBits");
    fillStopBits(m_sensorStopBits);
    m_sensorMode = makeCombo(m_sensorGroup, "sensorMode");
    m_sensorMode->addItem(tr("polled (one byte out, six samples back)"),
                          int(core::device::SensorMode::Polled));
    m_sensorMode->addItem(tr("stream (framed, sequence numbers, CRC)"),
                          int(core::device::SensorMode::Streaming));
    m_sensorRate = new QSpinBox(m_sensorGroup);
    m_sensorRate->setObjectName(QStringLiteral("sensorRate"));
    m_sensorRate->setRange(1, 20000);
    m_sensorRate->setValue(1000);
    m_sensorRate->setSuffix(tr(" Hz"));
    m_sensorRate->setToolTip(tr("The card's stream rate (set on the card or the emulator's --rate): "
                                "checked against what the baud rate can carry"));
    m_baudWarning = new QLabel(m_sensorGroup);
    m_baudWarning->setObjectName(QStringLiteral("baudWarning"));
    m_baudWarning->setWordWrap(true);
    sensorForm->addRow(tr("Port:"), m_sensorPort);
    sensorForm->addRow(tr("Baud:"), m_sensorBaud);
    sensorForm->addRow(tr("Parity:"), m_sensorParity);
    sensorForm->addRow(tr("Stop bits:"), m_sensorStopBits);
    sensorForm->addRow(tr("Mode:"), m_sensorMode);
    sensorForm->addRow(tr("Stream rate:"), m_sensorRate);
    sensorForm->addRow(m_baudWarning);
    for (QComboBox *c : {m_sensorBaud, m_sensorParity, m_sensorStopBits, m_sensorMode})
        connect(c, &QComboBox::currentTextChanged, this, [this] { updateBaudWarning(); });
    connect(m_sensorRate, &QSpinBox::valueChanged, this, [this] { updateBaudWarning(); });

    auto *ports = new QHBoxLayout;
    ports->addWidget(m_robotGroup);
    ports->addWidget(m_sensorGroup);
    auto *settingsLayout = new QVBoxLayout(m_settingsGroup);
    settingsLayout->addLayout(kindRow);
    settingsLayout->addLayout(ports);
    connect(m_serial, &QRadioButton::toggled, this, [this] { refreshEnabled(); });

    auto *linkRow = new QHBoxLayout;
    m_connect = new QPushButton(tr("Connect"), this);
    m_connect->setObjectName(QStringLiteral("connectButton"));
    connect(m_connect, &QPushButton::clicked, this, &ConnectionPanel::onConnect);
    m_disconnect = new QPushButton(tr("Disconnect"), this);
    m_disconnect->setObjectName(QStringLiteral("disconnectButton"));
    connect(m_disconnect, &QPushButton::clicked, this, [this] {
        if (m_context.cell)
            m_context.cell->disconnectCell();
    });
    m_linkState = new QLabel(this);
    m_linkState->setObjectName(QStringLiteral("linkState"));
    linkRow->addWidget(m_connect);
    linkRow->addWidget(m_disconnect);
    linkRow->addWidget(m_linkState, 1);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("errorLabel"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color:#c01010;"));
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);

    m_jogGroup = new QGroupBox(tr("Jog (force thresholds enforced by the cell)"), this);
    m_jogGroup->setObjectName(QStringLiteral("jogGroup"));
    auto *jogLayout = new QGridLayout(m_jogGroup);
    auto makeJog = [this, jogLayout](const char *name, const QString &text, int row, int col, auto action) {
        auto *b = new QPushButton(text, m_jogGroup);
        b->setObjectName(QString::fromLatin1(name));
        b->setMinimumHeight(kTouchPx); // pressed on the cell's touch screen, often with gloves
        connect(b, &QPushButton::clicked, this, action);
        jogLayout->addWidget(b, row, col);
        return b;
    };
    makeJog("jogPlusX", tr("+X"), 0, 0, [this] { jog(MoveKind::PlusX); });
    makeJog("jogMinusX", tr("−X"), 1, 0, [this] { jog(MoveKind::MinusX); });
    makeJog("jogPlusY", tr("+Y"), 0, 1, [this] { jog(MoveKind::PlusY); });
    makeJog("jogMinusY", tr("−Y"), 1, 1, [this] { jog(MoveKind::MinusY); });
    makeJog("jogPlusZ", tr("+Z (up)"), 0, 2, [this] { jog(MoveKind::RetractZ); });
    makeJog("jogMinusZ", tr("−Z (down)"), 1, 2, [this] { jog(MoveKind::InsertZ); });
    makeJog("jogPlusTheta", tr("+θ"), 0, 3, [this] { jog(MoveKind::PlusTheta); });
    makeJog("jogMinusTheta", tr("−θ"), 1, 3, [this] { jog(MoveKind::MinusTheta); });
    makeJog("gripperOpen", tr("Open gripper"), 0, 4, [this] {
        if (m_context.cell)
            m_context.cell->setGripperClosed(false);
    });
    makeJog("gripperClose", tr("Close gripper"), 1, 4, [this] {
        if (m_context.cell)
            m_context.cell->setGripperClosed(true);
    });
    makeJog("homeButton", tr("Home"), 0, 5, [this] {
        if (m_context.cell)
            m_context.cell->home();
    });
    m_jogSteps = new QSpinBox(m_jogGroup);
    m_jogSteps->setObjectName(QStringLiteral("jogSteps"));
    m_jogSteps->setRange(1, Move::kMaxSteps);
    // The box says what its number is; the tooltip, what one increment is.
    m_jogSteps->setSuffix(tr(" × increment"));
    m_jogSteps->setMinimumHeight(kTouchPx);
    m_jogSteps->setToolTip(
        tr("Move size in profile increments (0.5 mm in X/Y, 0.4 mm in Z, 1° in θ, §7.3.1)"));
    auto *stepsLabel = new QLabel(tr("Move size:"), m_jogGroup);
    stepsLabel->setObjectName(QStringLiteral("jogStepsLabel"));
    stepsLabel->setBuddy(m_jogSteps);
    auto *steps = new QHBoxLayout;
    steps->addWidget(stepsLabel);
    steps->addWidget(m_jogSteps, 1);
    jogLayout->addLayout(steps, 1, 5);
    m_pose = new QLabel(tr("pose: —"), m_jogGroup);
    m_pose->setObjectName(QStringLiteral("poseLabel"));
    jogLayout->addWidget(m_pose, 2, 0, 1, 6);

    m_jogReason = new QLabel(this);
    m_jogReason->setObjectName(QStringLiteral("jogReason"));

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_settingsGroup);
    layout->addLayout(linkRow);
    layout->addWidget(m_error);
    layout->addWidget(m_jogGroup);
    layout->addWidget(m_jogReason);
    layout->addStretch(1);
    updateBaudWarning();
}

void ConnectionPanel::connectCell()
{
    auto *cell = m_context.cell;
    connect(cell, &core::session::CellSession::linkChanged, this,
            [this](bool connected, const QString &description) {
                m_connected = connected;
                m_linkDescription = description;
                if (connected)
                    m_error->clear();
                refreshEnabled();
            });
    connect(cell, &core::session::CellSession::stateChanged, this,
            [this](core::session::CellState state, const QString &) {
                m_running = state == core::session::CellState::Running
                    || state == core::session::CellState::Stopping;
                refreshEnabled();
            });
    connect(cell, &core::session::CellSession::errorOccurred, this, [this](const QString &message) {
        m_error->setText(
            QStringLiteral("%1 %2").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), message));
        Q_EMIT statusMessage(message);
    });
    connect(cell, &core::session::CellSession::poseChanged, this, [this](const core::cell::Pose &p) {
        m_pose->setText(tr("pose: X %1 mm, Y %2 mm, Z %3 mm, θ %4°")
                            .arg(calibration::units::toMm(p.x), 0, 'f', 3)
                            .arg(calibration::units::toMm(p.y), 0, 'f', 3)
                            .arg(calibration::units::toMm(p.z), 0, 'f', 3)
                            .arg(calibration::units::toDeg(p.theta), 0, 'f', 2));
    });
}

void ConnectionPanel::rescanPorts()
{
    QStringList ports;
    for (const core::device::AvailablePort &port : core::device::PortEnumerator::availablePorts())
        ports << port.path;
    for (const QString &typed : m_typedPaths) {
        if (!ports.contains(typed))
            ports << typed;
    }
    for (QComboBox *c : {m_robotPort, m_sensorPort}) {
        const QString current = c->currentText();
        const QSignalBlocker block(c);
        c->clear();
        c->addItems(ports);
        c->setCurrentText(current);
    }
}

void ConnectionPanel::addTypedPort(const QString &path)
{
    const QString p = path.trimmed();
    if (p.isEmpty())
        return;
    if (!m_typedPaths.contains(p))
        m_typedPaths << p;
    for (QComboBox *c : {m_robotPort, m_sensorPort}) {
        if (c->findText(p) < 0) {
            const QString current = c->currentText();
            c->addItem(p);
            c->setCurrentText(current);
        }
    }
}

QStringList ConnectionPanel::portChoices() const
{
    QStringList out;
    for (int i = 0; i < m_robotPort->count(); ++i)
        out << m_robotPort->itemText(i);
    return out;
}

CellSettings ConnectionPanel::settings() const
{
    CellSettings s;
    s.kind = m_serial->isChecked() ? CellSettings::Kind::Serial : CellSettings::Kind::Simulated;
    fillSerial(s.robot.serial, m_robotPort, m_robotBaud, m_robotParity, m_robotStopBits);
    fillSerial(s.sensor.serial, m_sensorPort, m_sensorBaud, m_sensorParity, m_sensorStopBits);
    s.sensor.mode = static_cast<core::device::SensorMode>(m_sensorMode->currentData().toInt());
    return s;
}

Expected<CellSettings> ConnectionPanel::validatedSettings() const
{
    CellSettings s = settings();
    if (s.kind == CellSettings::Kind::Simulated)
        return s;
    if (s.robot.serial.portName.isEmpty())
        return makeError(tr("choose or type the robot controller's port"), {}, 0,
                         QStringLiteral("robot port"));
    if (s.sensor.serial.portName.isEmpty())
        return makeError(tr("choose or type the sensor DAQ's port"), {}, 0, QStringLiteral("sensor port"));
    if (s.robot.serial.portName == s.sensor.serial.portName)
        return makeError(
            tr("the robot and the sensor need a port each, both are %1").arg(s.robot.serial.portName), {}, 0,
            QStringLiteral("sensor port"));
    if (s.robot.serial.baudRate <= 0)
        return makeError(tr("must be a positive whole number"), {}, 0, QStringLiteral("robot baud"));
    if (s.sensor.serial.baudRate <= 0)
        return makeError(tr("must be a positive whole number"), {}, 0, QStringLiteral("sensor baud"));
    return s;
}

int ConnectionPanel::bitsPerFrame(const CellSettings &settings)
{
    const auto &serial = settings.sensor.serial;
    const int parityBits = serial.parity == QSerialPort::NoParity ? 0 : 1;
    const int stopBits = serial.stopBits == QSerialPort::OneStop ? 1 : 2; // 1.5 rounds up
    return core::device::DaqProtocol::kFrameSize * (1 + int(serial.dataBits) + parityBits + stopBits);
}

void ConnectionPanel::updateBaudWarning()
{
    const CellSettings s = settings();
    if (s.sensor.mode != core::device::SensorMode::Streaming || s.sensor.serial.baudRate <= 0) {
        m_baudWarning->clear();
        m_sensorRate->setEnabled(s.sensor.mode == core::device::SensorMode::Streaming);
        return;
    }
    m_sensorRate->setEnabled(true);
    const double maxRate = double(s.sensor.serial.baudRate) / bitsPerFrame(s);
    if (m_sensorRate->value() > maxRate)
        m_baudWarning->setText(
            tr("%1 baud carries at most %2 frames/s: %3 Hz will lose samples on a real line "
               "(a pseudo-terminal ignores the baud rate)")
                .arg(s.sensor.serial.baudRate)
                .arg(std::floor(maxRate))
                .arg(m_sensorRate->value()));
    else
        m_baudWarning->setText(
            tr("%1 baud carries up to %2 frames/s").arg(s.sensor.serial.baudRate).arg(std::floor(maxRate)));
}

void ConnectionPanel::onConnect()
{
    if (!m_context.cell)
        return;
    auto s = validatedSettings();
    if (!s) {
        m_error->setText(s.error().toString());
        return;
    }
    m_error->clear();
    m_linkState->setText(tr("connecting…"));
    m_context.cell->connectCell(*s);
}

void ConnectionPanel::jog(MoveKind kind)
{
    if (!m_context.cell)
        return;
    m_context.cell->jog(Move(kind, m_jogSteps->value()));
}

void ConnectionPanel::refreshEnabled()
{
    const bool haveCell = m_context.cell != nullptr;
    const bool serial = m_serial->isChecked();
    m_robotGroup->setEnabled(serial);
    m_sensorGroup->setEnabled(serial);
    m_settingsGroup->setEnabled(haveCell && !m_connected);
    m_connect->setEnabled(haveCell && !m_connected);
    m_disconnect->setEnabled(haveCell && m_connected && !m_running);

    if (!haveCell)
        m_jogReasonText = tr("No cell: this window was started without a cell worker.");
    else if (!m_connected)
        m_jogReasonText = tr("Not connected: connect the cell to jog.");
    else if (m_running)
        m_jogReasonText = tr("A batch is running: jogging is refused until it ends.");
    else
        m_jogReasonText.clear();
    m_jogGroup->setEnabled(m_jogReasonText.isEmpty());
    m_jogGroup->setToolTip(m_jogReasonText);
    m_jogReason->setText(m_jogReasonText);
    m_jogReason->setVisible(!m_jogReasonText.isEmpty());

    if (!haveCell)
        m_linkState->setText(tr("no cell"));
    else if (m_connected)
        m_linkState->setText(
            tr("connected: %1").arg(m_linkDescription.isEmpty() ? tr("cell") : m_linkDescription));
    else
        m_linkState->setText(tr("disconnected"));
    m_connect->setToolTip(haveCell ? (m_connected ? tr("Disconnect first to change the cell") : QString())
                                   : tr("No cell worker"));
}

void ConnectionPanel::prepareScreenshot()
{
    rescanPorts();
    refreshEnabled();
}

} // namespace sc::ui
