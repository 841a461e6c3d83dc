#pragma once

#include "calibration/Expected.h"
#include "core/access/Session.h"
#include "core/learning/TuningProfile.h"
#include "core/profiles/ProfileDiff.h"
#include "core/storage/Database.h"
#include "core/storage/Migration.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace sc::core::profiles {

/// @brief One stored tuning profile version without its document.
struct StoredProfileInfo
{
    qint64 id = 0; ///< 0 for the built-in thesis default (never stored)
    QString name;
    int version = 0;
    QString description;
    QDateTime createdAt; ///< UTC
    QString createdBy; ///< Session::actor() of who saved it
    bool active = false;
    bool builtIn = false; ///< the thesis default, returned by active() when none is stored

    /// {name, version, description, created_at, created_by, active, built_in}
    QJsonObject toJson() const;
};

/// @brief A stored tuning profile with its settings.
struct StoredProfile
{
    StoredProfileInfo info;
    learning::TuningProfile profile;
};

/**
 * @brief Named, versioned tuning profiles in the database (schema migration 5, "profiles";
 * issue 7). Saving never overwrites: each save of a name is its next version, and earlier
 * versions stay retrievable and diffable. At most one version is active per cell (the `cell`
 * column, "default" here, lets a plant database hold several cells). Saving needs
 * Permission::EditProfile and activating Permission::ActivateProfile (engineer), checked here
 * in core; both are written to the audit log in the same transaction as the change.
 * Activation is refused while a batch holds a live BatchLock: a profile in use by a running
 * batch cannot change under it.
 */
class ProfileStore
{
public:
    static constexpr const char *kDefaultCell = "default";

    explicit ProfileStore(storage::Database &database, QString cell = QString::fromLatin1(kDefaultCell))
        : m_db(database)
        , m_cell(std::move(cell))
    { }

    /// @brief Schema migration 5, "profiles": the profiles and the batch leases (BatchLock).
    static storage::Migration migration();

    /// @brief Validates @p profile (TuningProfileValidator; the first problem is returned with its
    /// field) and stores it as the next version of its name. The stored profile's `version` is the
    /// version assigned, whatever @p profile said.
    calibration::Expected<StoredProfileInfo> save(const learning::TuningProfile &profile,
                                                  const access::Session &by);
    /// @brief Every stored version, by name then newest version first.
    calibration::Expected<std::vector<StoredProfileInfo>> list() const;
    /// @brief Version @p version of @p name, or its latest version when none is given.
    calibration::Expected<StoredProfile> get(const QString &name, std::optional<int> version = {}) const;
    /// @brief Makes version @p version (latest when none) of @p name the cell's active profile;
    /// the built-in thesis default's name (nothing stored under it) goes back to it. Refused
    /// while a batch holds a live BatchLock on this cell.
    calibration::Expected<StoredProfileInfo> activate(const QString &name, std::optional<int> version,
                                                      const access::Session &by);
    /// @brief As get(), and the built-in thesis default (info.builtIn) when @p name is its name,
    /// @p version is none or its version, and nothing is stored under that name: so that it can
    /// be shown, diffed, activated (activate()) and used as a base like a stored profile.
    calibration::Expected<StoredProfile> getOrBuiltIn(const QString &name,
                                                      std::optional<int> version = {}) const;
    /// @brief The active profile; the built-in thesis default (info.builtIn) when none is active.
    calibration::Expected<StoredProfile> active() const;
    /// @brief The built-in thesis default, as active() and getOrBuiltIn() return it.
    static StoredProfile builtIn();

    /// @brief The fields that differ from @p before to @p after (ProfileDiff), by JSON path.
    static std::vector<FieldChange> diff(const learning::TuningProfile &before,
                                         const learning::TuningProfile &after)
    {
        return ProfileDiff::compute(before, after);
    }

    /// @brief The cell whose profiles and active choice this store reads and writes.
    const QString &cell() const { return m_cell; }

private:
    storage::Database &m_db;
    QString m_cell;
};

} // namespace sc::core::profiles
