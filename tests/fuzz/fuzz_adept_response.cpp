// Fuzzes the Adept controller's answer parser (`where` → four ASCII numbers, each CR LF): any
// garbage must end in Complete or Failed with a message, never a crash or an unbounded buffer.
#include "core/device/AdeptResponseParser.h"

#include <QByteArrayView>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    sc::core::device::AdeptResponseParser parser;
    std::size_t at = 0;
    while (at < size) {
        const std::size_t n = std::min<std::size_t>(1 + data[at] % 16, size - at);
        const auto status
            = parser.feed(QByteArrayView(reinterpret_cast<const char *>(data + at), qsizetype(n)));
        at += n;
        if (status != sc::core::device::AdeptResponseParser::Status::NeedMore)
            parser.reset();
    }
    return 0;
}
