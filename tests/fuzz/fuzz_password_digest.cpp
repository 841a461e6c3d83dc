// Fuzzes the parser of stored password digests (`pbkdf2-sha256$iterations$salt$digest`): a
// damaged users table must never crash a login or verify by accident.
#include "core/access/PasswordHash.h"

#include <QString>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QString stored = QString::fromUtf8(reinterpret_cast<const char *>(data), qsizetype(size));
    // Bound the work an input can ask for: the iteration count is part of the input.
    if (stored.section(QLatin1Char('$'), 1, 1).toLongLong() > 64)
        return 0;
    (void)sc::core::access::PasswordHash::verify(QStringLiteral("password"), stored);
    return 0;
}
