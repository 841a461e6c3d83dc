// Fuzzes the DAQ streaming-frame decoder (header, sequence, six samples, CRC-16): whatever the
// serial line delivers, it must resynchronise, count and never crash or over-read. The input is
// fed in pieces whose sizes come from the input itself, as a UART hands them over.
#include "core/device/DaqStreamDecoder.h"

#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    sc::core::device::DaqStreamDecoder decoder;
    std::vector<sc::core::cell::RawSample> out;
    std::size_t at = 0;
    std::int64_t t = 0;
    while (at < size) {
        const std::size_t piece = 1 + data[at] % 40;
        const std::size_t n = std::min(piece, size - at);
        decoder.feed(reinterpret_cast<const char *>(data + at), qsizetype(n), out, ++t);
        at += n;
    }
    return 0;
}
