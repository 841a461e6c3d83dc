#pragma once

#include "calibration/Expected.h"
#include "core/access/Session.h"
#include "core/learning/AssemblyRecord.h"
#include "core/learning/ExperienceBase.h"
#include "core/storage/Database.h"
#include "core/storage/Migration.h"

#include <QSqlQuery>
#include <QString>

#include <cstdint>
#include <memory>
#include <unordered_set>

namespace sc::core::storage {

/**
 * @brief The experience database and the assembly history in SQLite (issue 5).
 *
 * persistAssembly() writes one assembly — its row, every move record, the states it visited
 * and, when it succeeded, its example sequence — in ONE transaction, so a crash loses at most
 * the assembly in progress; only after the commit is the example added to the in-memory
 * ExperienceBase, so memory and file never disagree. load() rebuilds the base on start.
 *
 * Ids are assigned here (MAX(id) + 1 inside the transaction) rather than by the driver, and the
 * SQL is plain enough for any SQL database. The rows of an assembly are written through
 * statements prepared on the SQLite handle under @p database's connection (SqliteStatement),
 * which binds without Qt's per-value cost; reading goes through QSqlQuery. Use the store on the
 * thread that owns the Database and destroy it before the Database.
 */
class ExperienceStore
{
public:
    explicit ExperienceStore(Database &database);
    ~ExperienceStore();
    ExperienceStore(const ExperienceStore &) = delete;
    ExperienceStore &operator=(const ExperienceStore &) = delete;

    /// Schema migration version 3, "experience" (listed in Schema.cpp).
    static Migration migration();

    /// Replaces @p base's content by the stored examples; fills @p visited (when given) with
    /// every state any stored assembly visited (GI_L's memory).
    calibration::Expected<void> load(learning::ExperienceBase &base,
                                     std::unordered_set<learning::StateKey> *visited = nullptr);

    struct Persisted
    {
        std::int64_t assemblyId = 0;
        std::uint32_t sequenceId
            = 0; ///< 0 when no example was stored (failed assembly, or nothing carried the task)
        std::size_t sequenceSteps = 0;
    };
    /// Persists @p record in one transaction (see the class comment) and sets record.id. With
    /// @p base, a successful assembly's example (ExampleSequence::extract) joins it after the
    /// commit. Nothing is written, and @p base is untouched, when anything fails.
    calibration::Expected<Persisted> persistAssembly(learning::AssemblyRecord &record,
                                                     learning::ExperienceBase *base);

    /// The assembly with @p id and its moves, as stored.
    calibration::Expected<learning::AssemblyRecord> assembly(std::int64_t id);
    /// Stored assemblies, failed ones included.
    calibration::Expected<std::int64_t> assemblyCount();

    /// Writes the stored examples as ExperienceCsv (engineer level: the experience is the cell's
    /// know-how); the file is replaced whole or not at all. Returns the number of examples written.
    calibration::Expected<std::size_t> exportCsv(const QString &path, const access::Session &session);

    enum class ImportMode { Replace, Append };
    /// Reads an ExperienceCsv file (engineer level, audited) and stores its examples (Replace: instead of the
    /// stored ones) in one transaction; then reloads @p base (when given). Returns the number of examples
    /// read.
    calibration::Expected<std::size_t> importCsv(const QString &path, ImportMode mode,
                                                 const access::Session &session,
                                                 learning::ExperienceBase *base);

    /// Forgets the experience (engineer level, audited) — examples and visited states — in one transaction;
    /// the assembly history stays. Resets @p base (when given) after the commit.
    calibration::Expected<void> reset(const access::Session &session, learning::ExperienceBase *base);

private:
    calibration::Expected<void> prepare();

    Database &m_db;
    struct Statements;
    std::unique_ptr<Statements> m_statements;
};

} // namespace sc::core::storage
