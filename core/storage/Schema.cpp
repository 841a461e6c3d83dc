#include "core/storage/Schema.h"

#include "core/access/AccessSchema.h"
#include "core/live/TareStore.h"
#include "core/profiles/ProfileStore.h"
#include "core/storage/CalibrationStore.h"
#include "core/storage/ExperienceStore.h"

namespace sc::core::storage {

namespace {

std::vector<Migration> buildMigrations()
{
    std::vector<Migration> m;

    m.push_back({1,
                 QStringLiteral("meta"),
                 {QStringLiteral("CREATE TABLE meta (key VARCHAR(64) PRIMARY KEY, value TEXT NOT NULL)")}});

    // Keep each capability's migration in version order; 4 must follow 2 (calibrations) and
    // 3 (experience).
    m.push_back(CalibrationStore::migration());
    m.push_back(ExperienceStore::migration());
    m.push_back(access::AccessSchema::migration());
    m.push_back(profiles::ProfileStore::migration());
    m.push_back(live::TareStore::migration()); // 6 "live": keep after 5 (profiles)
    m.push_back(access::AccessSchema::headMigration()); // 7 "audit head": after 4 (access)

    return m;
}

} // namespace

const std::vector<Migration> &Schema::migrations()
{
    static const std::vector<Migration> kMigrations = buildMigrations();
    return kMigrations;
}

int Schema::latestVersion()
{
    const auto &m = migrations();
    return m.empty() ? 0 : m.back().version;
}

} // namespace sc::core::storage
