#include "core/device/AdeptProtocol.h"

#include <QList>
#include <QtMath>

#include <cmath>

namespace sc::core::device {

using calibration::makeError;

namespace {
constexpr double kMmPerM = 1000.0;
} // namespace

QByteArray AdeptProtocol::encodeCommand(AdeptCommand command)
{
    return QByteArray(1, static_cast<char>(command));
}

QByteArray AdeptProtocol::encodeMove(const cell::Pose &target)
{
    return encodeCommand(AdeptCommand::Move) + encodeFields(toController(target), kMoveDecimals);
}

QByteArray AdeptProtocol::encodeWhereAnswer(const cell::Pose &pose)
{
    return encodeFields(toController(pose), kWhereDecimals);
}

QByteArray AdeptProtocol::encodeFields(const std::array<double, kFieldCount> &fields, int decimals)
{
    QByteArray out;
    for (double v : fields) {
        // Never send "-0.000000": some controllers parse the sign separately.
        const double rounded = std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v;
        out += QByteArray::number(rounded, 'f', decimals);
        out += "\r\n";
    }
    return out;
}

std::array<double, AdeptProtocol::kFieldCount> AdeptProtocol::toController(const cell::Pose &pose)
{
    return {pose.x * kMmPerM, pose.y * kMmPerM, pose.z * kMmPerM, qRadiansToDegrees(pose.theta)};
}

cell::Pose AdeptProtocol::fromController(const std::array<double, kFieldCount> &fields)
{
    return {fields[0] / kMmPerM, fields[1] / kMmPerM, fields[2] / kMmPerM, qDegreesToRadians(fields[3])};
}

bool AdeptProtocol::isNumberByte(char c)
{
    return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E' || c == ' '
        || c == '\t';
}

Expected<double> AdeptProtocol::parseNumberLine(QByteArrayView line, int fieldIndex)
{
    const QString field = fieldName(fieldIndex);
    const QByteArray trimmed = line.toByteArray().trimmed();
    if (trimmed.isEmpty())
        return makeError(
            QStringLiteral("empty line where number %1 (%2) was expected").arg(fieldIndex + 1).arg(field), {},
            0, field);
    const QList<QByteArray> parts = trimmed.simplified().split(' ');
    if (parts.size() != 1)
        return makeError(QStringLiteral("line %1 holds %2 fields, expected one number per line")
                             .arg(fieldIndex + 1)
                             .arg(parts.size()),
                         {}, 0, field);
    for (char c : trimmed) {
        if (!isNumberByte(c))
            return makeError(QStringLiteral("'%1' is not a number (byte %2)")
                                 .arg(escape(trimmed), describeByte(static_cast<std::uint8_t>(c))),
                             {}, 0, field);
    }
    bool ok = false;
    const double v = trimmed.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return makeError(QStringLiteral("'%1' is not a number").arg(escape(trimmed)), {}, 0, field);
    return v;
}

std::optional<AdeptCommand> AdeptProtocol::commandFromByte(std::uint8_t byte)
{
    if (byte >= 0x01 && byte <= 0x05)
        return static_cast<AdeptCommand>(byte);
    return std::nullopt;
}

QString AdeptProtocol::commandName(AdeptCommand command)
{
    switch (command) {
    case AdeptCommand::Where:
        return QStringLiteral("where");
    case AdeptCommand::Move:
        return QStringLiteral("move");
    case AdeptCommand::CloseGripper:
        return QStringLiteral("close gripper");
    case AdeptCommand::OpenGripper:
        return QStringLiteral("open gripper");
    case AdeptCommand::Home:
        return QStringLiteral("home");
    }
    return QStringLiteral("command 0x%1").arg(static_cast<int>(command), 2, 16, QLatin1Char('0'));
}

QString AdeptProtocol::fieldName(int fieldIndex)
{
    static const char *const kNames[kFieldCount] = {"X", "Y", "Z", "T"};
    if (fieldIndex >= 0 && fieldIndex < kFieldCount)
        return QString::fromLatin1(kNames[fieldIndex]);
    return QStringLiteral("field %1").arg(fieldIndex + 1);
}

QString AdeptProtocol::describeByte(std::uint8_t byte)
{
    if (byte >= 0x21 && byte < 0x7F)
        return QStringLiteral("'%1'").arg(QChar(byte));
    return QStringLiteral("0x%1").arg(byte, 2, 16, QLatin1Char('0'));
}

QString AdeptProtocol::escape(QByteArrayView bytes)
{
    constexpr qsizetype kMax = 40;
    QString out;
    for (qsizetype i = 0; i < bytes.size() && i < kMax; ++i) {
        const auto b = static_cast<std::uint8_t>(bytes[i]);
        if (b >= 0x20 && b < 0x7F && b != '\\')
            out += QChar(b);
        else
            out += QStringLiteral("\\x%1").arg(b, 2, 16, QLatin1Char('0'));
    }
    if (bytes.size() > kMax)
        out += QStringLiteral("...");
    return out;
}

} // namespace sc::core::device
