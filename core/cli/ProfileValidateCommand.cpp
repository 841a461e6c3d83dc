#include "core/cli/ProfileValidateCommand.h"

#include "core/cli/ExitCode.h"
#include "core/learning/TuningProfileJson.h"

namespace sc::core::cli {

void ProfileValidateCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Tuning profile JSON file."));
}

int ProfileValidateCommand::run(const QCommandLineParser &, const QStringList &positional, CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(QStringLiteral("profile validate: expected one FILE"));
        return kExitUsage;
    }
    auto profile = learning::TuningProfileJson::read(positional.first());
    if (!profile) {
        const calibration::Error &e = profile.error();
        if (out.json())
            out.document({{QStringLiteral("file"), positional.first()},
                          {QStringLiteral("valid"), false},
                          {QStringLiteral("error"),
                           QJsonObject {{QStringLiteral("message"), e.message},
                                        {QStringLiteral("file"), e.file},
                                        {QStringLiteral("line"), e.line},
                                        {QStringLiteral("field"), e.field}}}});
        out.error(e);
        return kExitFailure;
    }
    if (out.json())
        out.document({{QStringLiteral("file"), positional.first()},
                      {QStringLiteral("valid"), true},
                      {QStringLiteral("name"), profile->name},
                      {QStringLiteral("version"), profile->version}});
    else
        out.text(QStringLiteral("%1: valid (profile '%2' version %3)")
                     .arg(positional.first(), profile->name)
                     .arg(profile->version));
    return kExitOk;
}

} // namespace sc::core::cli
