// Fuzzes the ATI `.cal` (XML) reader: malformed XML, missing axes, bad numbers and odd units
// must be refused with a message.
#include "calibration/AtiCalibrationFile.h"

#include <QByteArray>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray xml(reinterpret_cast<const char *>(data), qsizetype(size));
    auto cal = sc::calibration::AtiCalibrationFile::parse(xml, QStringLiteral("fuzz.cal"));
    if (cal)
        (void)sc::calibration::AtiCalibrationFile::toDocument(*cal);
    else
        (void)cal.error().toString();
    return 0;
}
