#include "core/device/Crc16.h"

#include <array>

namespace sc::core::device {

namespace {

constexpr std::array<std::uint16_t, 256> makeTable()
{
    std::array<std::uint16_t, 256> table {};
    for (unsigned i = 0; i < 256; ++i) {
        auto crc = static_cast<std::uint16_t>(i << 8);
        for (int bit = 0; bit < 8; ++bit)
            crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ Crc16::kPolynomial : crc << 1);
        table[i] = crc;
    }
    return table;
}

// Byte-wise table: the decoder must keep up with 7 kHz streams on a shared core.
constexpr std::array<std::uint16_t, 256> kTable = makeTable();

} // namespace

std::uint16_t Crc16::compute(const void *data, std::size_t size, std::uint16_t crc)
{
    const auto *bytes = static_cast<const std::uint8_t *>(data);
    for (std::size_t i = 0; i < size; ++i)
        crc = static_cast<std::uint16_t>((crc << 8) ^ kTable[((crc >> 8) ^ bytes[i]) & 0xFF]);
    return crc;
}

} // namespace sc::core::device
