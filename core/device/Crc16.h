#pragma once

#include <cstddef>
#include <cstdint>

namespace sc::core::device {

/**
 * @brief CRC-16/CCITT-FALSE (polynomial 0x1021, init 0xFFFF, no reflection, xorout 0x0000;
 * check value 0x29B1 for "123456789"), the checksum of the DAQ streaming frames.
 *
 * Chosen because it is the most widely implemented 16-bit CRC on small microcontrollers
 * (the card is an MC68HC705C8, App. F4) and detects every burst error up to 16 bits.
 */
class Crc16
{
public:
    static constexpr std::uint16_t kPolynomial = 0x1021;
    static constexpr std::uint16_t kInit = 0xFFFF;
    static constexpr std::uint16_t kCheckValue = 0x29B1; ///< CRC of the ASCII bytes "123456789"

    /// @brief CRC of @p size bytes at @p data, starting from @p crc (to chain blocks).
    static std::uint16_t compute(const void *data, std::size_t size, std::uint16_t crc = kInit);
};

} // namespace sc::core::device
