#pragma once

#include "calibration/Expected.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>

namespace sc::core::device {

using calibration::Expected;

/// How the DAQ card delivers samples.
enum class SensorMode {
    Polled, ///< host sends one byte, card answers one sample (App. B4)
    Streaming, ///< card sends framed samples at a fixed rate (SplineCell extension)
};

/**
 * @brief Byte layouts of the sensor DAQ card (App. B4, F4: MC68HC705C8, 16-bit bipolar ADC).
 * Pure, no I/O.
 *
 * Polled answer (12 bytes): six two's-complement 16-bit samples, element 1 first, each sent
 * high byte first. The thesis says only "two characters of 8 bits are transmitted" per element
 * (App. B4); high byte first is our choice, because the 68HC05 family is big-endian and its
 * ADC drivers conventionally shift the MSB out first.
 *
 * Streaming frame (18 bytes, all fields big-endian):
 * | offset | size | field |
 * |---|---|---|
 * | 0 | 2 | sync 0xA5 0x5A |
 * | 2 | 2 | sequence number, +1 per frame, wraps at 65536 |
 * | 4 | 12 | six samples as in the polled answer |
 * | 16 | 2 | CRC-16/CCITT-FALSE over bytes 2..15 (sequence and samples) |
 * 18 bytes at 1 kHz are 18 kB/s: over a real RS-232 line that needs ≥ 230400 baud (8N1);
 * 115200 baud carries at most 640 frames/s.
 */
class DaqProtocol
{
public:
    using Counts = std::array<std::int16_t, 6>;

    static constexpr std::uint8_t kPollRequest = 0x01; ///< any byte starts a sample (App. B4); we send 0x01
    static constexpr int kPollAnswerSize = 12;
    static constexpr std::uint8_t kSync0 = 0xA5;
    static constexpr std::uint8_t kSync1 = 0x5A;
    static constexpr int kFrameSize = 18;
    static constexpr int kCrcOffset = 16;

    /// @brief The 12-byte polled answer.
    static QByteArray encodePollAnswer(const Counts &counts);
    /// @brief Decodes exactly 12 bytes; a shorter or longer answer is an error.
    static Expected<Counts> decodePollAnswer(QByteArrayView bytes);
    /// @brief Writes one 18-byte frame at @p out.
    static void encodeFrame(std::uint16_t sequence, const Counts &counts, char *out);
    static QByteArray encodeFrame(std::uint16_t sequence, const Counts &counts);
    /// @brief Six samples from 12 big-endian bytes at @p in.
    static Counts readCounts(const char *in);

    /// @brief "polled" or "stream", the names parseMode() reads.
    static QString modeName(SensorMode mode);
    /// @brief "polled" or "stream" (also "streaming").
    static std::optional<SensorMode> parseMode(const QString &name);
};

} // namespace sc::core::device
