#pragma once

#include "calibration/Expected.h"
#include "core/learning/Move.h"
#include "core/session/CellSettings.h"
#include "ui/AppContext.h"
#include "ui/Panel.h"

#include <QStringList>

class QComboBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace sc::ui {

/**
 * @brief Which cell the worker drives and how it is reached (issue 6): the simulated cell or
 * the two serial ports (robot controller, sensor DAQ) from the system's list (core::device::PortEnumerator)
 * or a typed path (pseudo-terminals of `splinecell-cli emulate`), with baud, parity, stop bits
 * and the sensor's mode; connect and disconnect; the link state; and jog controls.
 *
 * Every action is a call on the CellSession, answered by its signals (linkChanged,
 * poseChanged, errorOccurred): the panel never waits on the cell. The worker enforces the
 * force thresholds while jogging; its refusals show here. Controls that cannot act say why
 * (no cell, not connected, a batch running).
 */
class ConnectionPanel : public Panel
{
    Q_OBJECT
public:
    explicit ConnectionPanel(const AppContext &context, QWidget *parent = nullptr);

    QString panelId() const override { return QStringLiteral("connection"); }
    QString title() const override { return tr("Connection"); }
    void prepareScreenshot() override;

    /// @brief The settings the widgets describe (not validated).
    core::session::CellSettings settings() const;
    /// @brief settings(), refused when a serial cell lacks a port, uses one port twice or has
    /// a bad baud rate (the message names the field).
    calibration::Expected<core::session::CellSettings> validatedSettings() const;
    /// @brief Re-reads the system's serial ports (typed paths stay in the lists).
    void rescanPorts();
    /// @brief Adds @p path to both port lists (a pseudo-terminal the system does not list).
    void addTypedPort(const QString &path);
    QStringList portChoices() const;
    bool isConnected() const { return m_connected; }
    /// Why the jog controls are disabled; empty when they are enabled.
    QString jogDisabledReason() const { return m_jogReasonText; }

    /// Serial bits per streamed frame: 18 bytes (DaqProtocol) of 8N1 = 10 bits each.
    static int bitsPerFrame(const core::session::CellSettings &settings);

private:
    void build();
    void connectCell();
    void refreshEnabled();
    void updateBaudWarning();
    void onConnect();
    void jog(core::learning::MoveKind kind);

    AppContext m_context;
    bool m_connected = false;
    bool m_running = false;
    QString m_linkDescription;
    QString m_jogReasonText;
    QStringList m_typedPaths;

    QRadioButton *m_simulated = nullptr;
    QRadioButton *m_serial = nullptr;
    QGroupBox *m_settingsGroup = nullptr;
    QGroupBox *m_robotGroup = nullptr;
    QGroupBox *m_sensorGroup = nullptr;
    QComboBox *m_robotPort = nullptr;
    QComboBox *m_robotBaud = nullptr;
    QComboBox *m_robotParity = nullptr;
    QComboBox *m_robotStopBits = nullptr;
    QComboBox *m_sensorPort = nullptr;
    QComboBox *m_sensorBaud = nullptr;
    QComboBox *m_sensorParity = nullptr;
    QComboBox *m_sensorStopBits = nullptr;
    QComboBox *m_sensorMode = nullptr;
    QSpinBox *m_sensorRate = nullptr;
    QLabel *m_baudWarning = nullptr;
    QPushButton *m_rescan = nullptr;
    QPushButton *m_connect = nullptr;
    QPushButton *m_disconnect = nullptr;
    QLabel *m_linkState = nullptr;
    QLabel *m_error = nullptr;
    QLabel *m_pose = nullptr;
    QGroupBox *m_jogGroup = nullptr;
    QSpinBox *m_jogSteps = nullptr;
    QLabel *m_jogReason = nullptr;
};

} // namespace sc::ui
