#pragma once

#include "calibration/Expected.h"
#include "core/learning/TuningProfile.h"

#include <QString>

#include <optional>

namespace sc::core::profiles {

class ProfileStore;

/**
 * @brief A profile named on a command line: a JSON file path, or a stored profile's NAME or
 * NAME@VERSION. An existing file, or a text ending in ".json", is a file; anything else is a
 * stored name.
 */
class ProfileReference
{
public:
    /// @brief Reads the profile @p spec names; @p store may be null when only files are possible.
    static calibration::Expected<learning::TuningProfile> resolve(const QString &spec,
                                                                  const ProfileStore *store);
    /// @brief Splits "NAME@VERSION"; nullopt version when there is none; an error for a bad version.
    static calibration::Expected<std::pair<QString, std::optional<int>>> parseName(const QString &spec);
    /// @brief True for a text ending in ".json" (any case) or naming an existing file.
    static bool isFile(const QString &spec);
};

} // namespace sc::core::profiles
