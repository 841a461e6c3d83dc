#pragma once

#include <QSerialPort>
#include <QString>

namespace sc::core::device {

/**
 * @brief How to open one serial port: the line settings plus the bounded waits of the link.
 * The defaults are the robot controller's (App. G `ARUNrob.cpp`: `PC8250 port(COM2, 9600)`,
 * 8N1); the sensor card goes up to 115200 baud on RS-232 (App. F4) and higher on a pty.
 */
struct SerialSettings
{
    QString portName; ///< "/dev/ttyUSB0", "ttyS1" or a pseudo-terminal path (symlinks allowed)
    qint32 baudRate = 9600;
    QSerialPort::DataBits dataBits = QSerialPort::Data8;
    QSerialPort::Parity parity = QSerialPort::NoParity;
    QSerialPort::StopBits stopBits = QSerialPort::OneStop;
    QSerialPort::FlowControl flowControl = QSerialPort::NoFlowControl;
    int responseTimeoutMs = 1000; ///< longest silence accepted while an answer is due
    int writeTimeoutMs = 1000; ///< longest wait for the bytes to leave
    bool autoReconnect = true; ///< after an unplug, each call first tries to reopen the port

    /// @brief "/dev/ttyUSB0 9600 8N1" for descriptions and errors.
    QString describe() const;
    /// @brief Parses "N", "E", "O", "S", "M" (or none/even/odd/space/mark).
    static bool parseParity(const QString &text, QSerialPort::Parity &out);
    /// @brief Parses "1", "1.5", "2".
    static bool parseStopBits(const QString &text, QSerialPort::StopBits &out);
};

} // namespace sc::core::device
