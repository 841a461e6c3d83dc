#pragma once

#include "calibration/Expected.h"
#include "core/learning/TuningProfile.h"

#include <QJsonObject>
#include <QString>

namespace sc::core::learning {

/**
 * @brief Reads and writes a TuningProfile as JSON (format "splinecell-tuning-profile",
 * version 1). The file is in the units an engineer reads: mm, deg, N, N·m, N/mm; keys say the
 * unit. Reading is strict — a missing, mistyped or unknown field is refused with its path — and
 * the result is validated (TuningProfileValidator), so a profile read is a usable profile.
 */
class TuningProfileJson
{
public:
    static constexpr int kFormatVersion = 1;

    /// The document in the file's units (mm, deg, N, N·m); the profile is not validated.
    static QJsonObject toJson(const TuningProfile &profile);
    /// @p source names the origin in errors (a file path, or empty).
    static calibration::Expected<TuningProfile> fromJson(const QJsonObject &object,
                                                         const QString &source = {});

    /// Reads, parses strictly and validates @p path; errors name the file and the field's path.
    static calibration::Expected<TuningProfile> read(const QString &path);
    /// Replaces @p path atomically (QSaveFile); the profile is written as given, not validated.
    static calibration::Expected<void> write(const QString &path, const TuningProfile &profile);
};

} // namespace sc::core::learning
