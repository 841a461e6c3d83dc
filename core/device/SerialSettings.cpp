#include "core/device/SerialSettings.h"

namespace sc::core::device {

QString SerialSettings::describe() const
{
    QChar parityChar = QLatin1Char('N');
    switch (parity) {
    case QSerialPort::EvenParity:
        parityChar = QLatin1Char('E');
        break;
    case QSerialPort::OddParity:
        parityChar = QLatin1Char('O');
        break;
    case QSerialPort::SpaceParity:
        parityChar = QLatin1Char('S');
        break;
    case QSerialPort::MarkParity:
        parityChar = QLatin1Char('M');
        break;
    default:
        break;
    }
    const QString stop = stopBits == QSerialPort::OneAndHalfStop
        ? QStringLiteral("1.5")
        : QString::number(static_cast<int>(stopBits));
    return QStringLiteral("%1 %2 %3%4%5")
        .arg(portName)
        .arg(baudRate)
        .arg(static_cast<int>(dataBits))
        .arg(parityChar)
        .arg(stop);
}

bool SerialSettings::parseParity(const QString &text, QSerialPort::Parity &out)
{
    const QString t = text.trimmed().toLower();
    if (t == QLatin1String("n") || t == QLatin1String("none"))
        out = QSerialPort::NoParity;
    else if (t == QLatin1String("e") || t == QLatin1String("even"))
        out = QSerialPort::EvenParity;
    else if (t == QLatin1String("o") || t == QLatin1String("odd"))
        out = QSerialPort::OddParity;
    else if (t == QLatin1String("s") || t == QLatin1String("space"))
        out = QSerialPort::SpaceParity;
    else if (t == QLatin1String("m") || t == QLatin1String("mark"))
        out = QSerialPort::MarkParity;
    else
        return false;
    return true;
}

bool SerialSettings::parseStopBits(const QString &text, QSerialPort::StopBits &out)
{
    const QString t = text.trimmed();
    if (t == QLatin1String("1"))
        out = QSerialPort::OneStop;
    else if (t == QLatin1String("1.5"))
        out = QSerialPort::OneAndHalfStop;
    else if (t == QLatin1String("2"))
        out = QSerialPort::TwoStop;
    else
        return false;
    return true;
}

} // namespace sc::core::device
