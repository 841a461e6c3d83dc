// Fuzzes the per-element calibration CSV reader: every input is either a calibration set or an
// error naming the line and field.
#include "calibration/ElementCsvReader.h"

#include <QString>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QString text = QString::fromUtf8(reinterpret_cast<const char *>(data), qsizetype(size));
    auto set = sc::calibration::ElementCsvReader::parse(text, QStringLiteral("fuzz.csv"));
    if (!set)
        (void)set.error().toString();
    return 0;
}
