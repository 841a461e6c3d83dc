#include "core/device/DaqProtocol.h"

#include "core/device/Crc16.h"

namespace sc::core::device {

namespace {

void putU16(char *out, std::uint16_t v)
{
    out[0] = static_cast<char>(v >> 8);
    out[1] = static_cast<char>(v & 0xFF);
}

void putCounts(char *out, const DaqProtocol::Counts &counts)
{
    for (std::size_t i = 0; i < counts.size(); ++i)
        putU16(out + 2 * i, static_cast<std::uint16_t>(counts[i]));
}

} // namespace

QByteArray DaqProtocol::encodePollAnswer(const Counts &counts)
{
    QByteArray out(kPollAnswerSize, Qt::Uninitialized);
    putCounts(out.data(), counts);
    return out;
}

DaqProtocol::Counts DaqProtocol::readCounts(const char *in)
{
    Counts counts {};
    const auto *b = reinterpret_cast<const std::uint8_t *>(in);
    for (std::size_t i = 0; i < counts.size(); ++i)
        counts[i] = static_cast<std::int16_t>(static_cast<std::uint16_t>((b[2 * i] << 8) | b[2 * i + 1]));
    return counts;
}

Expected<DaqProtocol::Counts> DaqProtocol::decodePollAnswer(QByteArrayView bytes)
{
    if (bytes.size() != kPollAnswerSize)
        return calibration::makeError(
            QStringLiteral("%1 answer: %2 bytes, expected %3 (six 16-bit samples)")
                .arg(bytes.size() < kPollAnswerSize ? QStringLiteral("short") : QStringLiteral("overlong"))
                .arg(bytes.size())
                .arg(kPollAnswerSize));
    return readCounts(bytes.data());
}

void DaqProtocol::encodeFrame(std::uint16_t sequence, const Counts &counts, char *out)
{
    out[0] = static_cast<char>(kSync0);
    out[1] = static_cast<char>(kSync1);
    putU16(out + 2, sequence);
    putCounts(out + 4, counts);
    putU16(out + kCrcOffset, Crc16::compute(out + 2, kCrcOffset - 2));
}

QByteArray DaqProtocol::encodeFrame(std::uint16_t sequence, const Counts &counts)
{
    QByteArray out(kFrameSize, Qt::Uninitialized);
    encodeFrame(sequence, counts, out.data());
    return out;
}

QString DaqProtocol::modeName(SensorMode mode)
{
    return mode == SensorMode::Polled ? QStringLiteral("polled") : QStringLiteral("stream");
}

std::optional<SensorMode> DaqProtocol::parseMode(const QString &name)
{
    if (name == QLatin1String("polled"))
        return SensorMode::Polled;
    if (name == QLatin1String("stream") || name == QLatin1String("streaming"))
        return SensorMode::Streaming;
    return std::nullopt;
}

} // namespace sc::core::device
