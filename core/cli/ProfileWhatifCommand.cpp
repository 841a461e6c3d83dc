#include "core/cli/ProfileWhatifCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/profiles/ProfileReference.h"
#include "core/profiles/ProfileStore.h"
#include "core/profiles/WhatIf.h"

#include <cstdio>
#include <unistd.h>

namespace sc::core::cli {

void ProfileWhatifCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Candidate profile: FILE or stored NAME[@VERSION]."));
    parser.addOption({QStringLiteral("assemblies"),
                      QStringLiteral("Simulated assemblies per profile (default 30)."), QStringLiteral("N"),
                      QStringLiteral("30")});
    parser.addOption({QStringLiteral("seed"),
                      QStringLiteral("Seed of the parts' initial errors (default 1)."), QStringLiteral("S"),
                      QStringLiteral("1")});
    DatabaseOption::add(parser);
}

int ProfileWhatifCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(QStringLiteral("profile whatif: expected one FILE"));
        return kExitUsage;
    }
    bool ok = false;
    const int assemblies = parser.value(QStringLiteral("assemblies")).toInt(&ok);
    if (!ok || assemblies < 1 || assemblies > 100000) {
        out.error(QStringLiteral("profile whatif: --assemblies must be a whole number 1…100000"));
        return kExitUsage;
    }
    const std::uint64_t seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok) {
        out.error(QStringLiteral("profile whatif: --seed must be a whole number 0…18446744073709551615"));
        return kExitUsage;
    }
    // The active profile is the database's; nothing is written to it.
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                   DatabaseOption::needing(profiles::ProfileStore::migration().version,
                                                           QStringLiteral("stored tuning profiles")));
    if (!db)
        return kExitFailure;
    profiles::ProfileStore store(*db);
    auto candidate = profiles::ProfileReference::resolve(positional.first(), &store);
    if (!candidate) {
        out.error(candidate.error());
        return kExitFailure;
    }
    auto active = store.active();
    if (!active) {
        out.error(active.error());
        return kExitFailure;
    }
    // Progress for a person at a terminal; nothing for scripts and logs (as learn's bar).
    const bool terminal = ::isatty(fileno(stderr)) != 0;
    auto result
        = profiles::WhatIf::run(*candidate, active->profile, assemblies, seed, [&](int done, int total) {
              if (!out.json() && terminal)
                  out.progress(QStringLiteral("\rsimulated %1 of %2 assemblies").arg(done).arg(total));
          });
    if (!out.json())
        out.progress(QStringLiteral("\n"));
    if (!result) {
        out.error(result.error());
        return kExitFailure;
    }
    if (out.json()) {
        QJsonObject o = result->toJson();
        o.insert(QStringLiteral("database"), db->path());
        out.document(o);
        return kExitOk;
    }
    const auto line = [&](const QString &what, const profiles::WhatIfCurve &c) {
        out.text(QStringLiteral("%1 %2 v%3: success %4 %, mean moves first 10 %5, last 20 %6, GI_L %7")
                     .arg(what, -10)
                     .arg(c.profileName)
                     .arg(c.profileVersion)
                     .arg(100.0 * c.summary.successRate, 0, 'f', 1)
                     .arg(c.summary.meanMovesFirst10, 0, 'f', 1)
                     .arg(c.summary.meanMovesLast20, 0, 'f', 1)
                     .arg(c.summary.giL ? QString::number(*c.summary.giL, 'f', 3) : QStringLiteral("—")));
    };
    out.text(
        QStringLiteral("%1 simulated assemblies per profile, seed %2, same parts").arg(assemblies).arg(seed));
    line(QStringLiteral("candidate"), result->candidate);
    line(QStringLiteral("active"), result->active);
    return kExitOk;
}

} // namespace sc::core::cli
