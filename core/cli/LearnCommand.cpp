#include "core/cli/LearnCommand.h"

#include "core/assembly/Campaign.h"
#include "core/cli/CampaignReportOutput.h"
#include "core/cli/CliCredentials.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/storage/Database.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cstdio>
#include <map>
#include <unistd.h>

namespace sc::core::cli {

void LearnCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption({QStringLiteral("assemblies"), QStringLiteral("Number of assemblies (1..1000000)."),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("seed"),
                      QStringLiteral("Seed of the parts' initial errors (default 1)."), QStringLiteral("S"),
                      QStringLiteral("1")});
    parser.addOption(
        {QStringLiteral("strategy"),
         QStringLiteral("learned (default), fixed (the rule of Fig. 5.9), or induction (the learned "
                        "strategy without its examples: what learning by examples adds)."),
         QStringLiteral("learned|fixed|induction"), QStringLiteral("learned")});
    parser.addOption({QStringLiteral("part"), QStringLiteral("spline (default) or plain."),
                      QStringLiteral("spline|plain"), QStringLiteral("spline")});
    parser.addOption({QStringLiteral("fresh"),
                      QStringLiteral("Start from an empty experience database (engineer level; audited).")});
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

int LearnCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("learn: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    if (!parser.isSet(QStringLiteral("assemblies"))) {
        out.error(QStringLiteral("learn: --assemblies is required"));
        return kExitUsage;
    }
    assembly::CampaignOptions options;
    bool ok = false;
    options.assemblies = parser.value(QStringLiteral("assemblies")).toInt(&ok);
    if (!ok || options.assemblies < 1 || options.assemblies > 1000000) {
        out.error(QStringLiteral("learn: --assemblies '%1' must be a whole number from 1 to 1000000")
                      .arg(parser.value(QStringLiteral("assemblies"))));
        return kExitUsage;
    }
    options.seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok) {
        out.error(QStringLiteral("learn: --seed '%1' is not a whole number")
                      .arg(parser.value(QStringLiteral("seed"))));
        return kExitUsage;
    }
    options.strategy = parser.value(QStringLiteral("strategy"));
    if (options.strategy != QLatin1String("learned") && options.strategy != QLatin1String("fixed")
        && options.strategy != QLatin1String("induction")) {
        out.error(QStringLiteral("learn: --strategy must be 'learned', 'fixed' or 'induction', not '%1'")
                      .arg(options.strategy));
        return kExitUsage;
    }
    options.part = parser.value(QStringLiteral("part"));
    if (options.part != QLatin1String("spline") && options.part != QLatin1String("plain")) {
        out.error(QStringLiteral("learn: --part must be 'spline' or 'plain', not '%1'").arg(options.part));
        return kExitUsage;
    }
    options.fresh = parser.isSet(QStringLiteral("fresh"));

    auto signedIn = CliCredentials::openAndSignIn(parser, out);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    options.session = session;

    // A progress bar on stderr for a person at a terminal; nothing for scripts and logs.
    const bool bar = ::isatty(fileno(stderr)) && options.assemblies >= 20;
    int lastPercent = -1;
    auto report = assembly::Campaign::run(options, db.get(), [&](const assembly::AssemblyResult &r) {
        if (!bar)
            return;
        const int percent = (r.index + 1) * 100 / options.assemblies;
        if (percent == lastPercent)
            return;
        lastPercent = percent;
        const int filled = percent / 5;
        out.progress(QStringLiteral("\r[%1%2] %3% (%4/%5)")
                         .arg(QString(filled, QLatin1Char('#')), QString(20 - filled, QLatin1Char(' ')))
                         .arg(percent, 3)
                         .arg(r.index + 1)
                         .arg(options.assemblies));
        if (r.index + 1 == options.assemblies)
            out.progress(QStringLiteral("\n"));
    });
    if (!report) {
        out.error(QStringLiteral("learn: %1").arg(report.error().toString()));
        return kExitFailure;
    }
    CampaignReportOutput::write(*report,
                                QStringLiteral("%1 strategy, %2 part, seed %3, database %4")
                                    .arg(options.strategy, options.part)
                                    .arg(options.seed)
                                    .arg(db->path()),
                                options.profile.gradingExcludeFirst, out);
    return kExitOk;
}

} // namespace sc::core::cli
