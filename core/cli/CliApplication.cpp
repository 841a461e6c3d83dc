#include "core/cli/CliApplication.h"

#include "core/cli/ExitCode.h"

#include "splinecell/Version.h"

#include <QCommandLineOption>

namespace sc::core::cli {

namespace {

/**
 * The command's usage line, "Usage: splinecell-cli calibrate check [options] LOADING.csv".
 * QCommandLineParser starts its own with the program's argv[0] (a path, or nothing at all), not
 * with the command words; the options and positional arguments after it are right.
 */
QString usageLine(const QCommandLineParser &parser, const QString &name)
{
    const QString help = parser.helpText();
    const QString first = help.left(help.indexOf(QLatin1Char('\n')));
    const qsizetype options = first.indexOf(QLatin1String(" [options]"));
    return QStringLiteral("Usage: splinecell-cli ") + name
        + (options >= 0 ? first.mid(options) : QStringLiteral(" [options]"));
}

/// The command's --help text, starting with usageLine.
QString helpText(const QCommandLineParser &parser, const QString &name)
{
    const QString help = parser.helpText();
    const qsizetype eol = help.indexOf(QLatin1Char('\n'));
    return usageLine(parser, name) + (eol >= 0 ? help.mid(eol) : QStringLiteral("\n"));
}

} // namespace

CliApplication::CliApplication(std::vector<std::unique_ptr<Command>> commands)
    : m_commands(std::move(commands))
{ }

QString CliApplication::usage() const
{
    QString text = QStringLiteral("Usage: splinecell-cli <command> [options]\n\n"
                                  "SplineCell %1 — headless access to everything the GUI does.\n\n"
                                  "Commands:\n")
                       .arg(QString::fromLatin1(sc::kVersion));
    int width = 0;
    for (const auto &c : m_commands)
        width = std::max(width, int(c->words().join(QLatin1Char(' ')).size()));
    for (const auto &c : m_commands)
        text += QStringLiteral("  %1  %2\n").arg(c->words().join(QLatin1Char(' ')), -width).arg(c->summary());
    text += QStringLiteral("\n'splinecell-cli <command> --help' describes a command's options.\n"
                           "Every command accepts --json (one JSON document on stdout).\n"
                           "Exit codes: 0 success, 1 failure, 2 usage error.\n");
    return text;
}

Command *CliApplication::find(const QStringList &args, int &wordCount) const
{
    Command *best = nullptr;
    wordCount = 0;
    for (const auto &c : m_commands) {
        const QStringList words = c->words();
        if (words.size() > args.size() || words.size() <= wordCount)
            continue;
        if (args.mid(0, words.size()) == words) {
            best = c.get();
            wordCount = int(words.size());
        }
    }
    return best;
}

int CliApplication::run(const QStringList &arguments, CliOutput &out)
{
    const QStringList args = arguments.mid(1);
    if (args.isEmpty()) {
        out.error(QStringLiteral("no command given\n\n") + usage());
        return kExitUsage;
    }
    if (args.first() == QLatin1String("--help") || args.first() == QLatin1String("-h")
        || args.first() == QLatin1String("help")) {
        std::fputs(usage().toLocal8Bit().constData(), stdout);
        return kExitOk;
    }
    if (args.first() == QLatin1String("--version") || args.first() == QLatin1String("-v")) {
        std::printf("splinecell-cli %s\n", sc::kVersion);
        return kExitOk;
    }

    int wordCount = 0;
    Command *command = find(args, wordCount);
    if (!command) {
        // Name the commands that start with the same word, so "db" alone says what follows it.
        QStringList near;
        for (const auto &c : m_commands)
            if (c->words().first() == args.first())
                near << c->words().join(QLatin1Char(' '));
        if (!near.isEmpty())
            out.error(QStringLiteral("'%1' needs a sub-command: %2")
                          .arg(args.first(), near.join(QStringLiteral(", "))));
        else
            out.error(QStringLiteral("unknown command '%1'\n\n").arg(args.first()) + usage());
        return kExitUsage;
    }

    const QString name = command->words().join(QLatin1Char(' '));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("splinecell-cli %1 — %2").arg(name, command->summary()));
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help."));
    const QCommandLineOption json(QStringLiteral("json"),
                                  QStringLiteral("Print one JSON document on stdout."));
    parser.addOption(help);
    parser.addOption(json);
    command->configure(parser);

    QStringList parseArgs {QStringLiteral("splinecell-cli ") + name};
    parseArgs += args.mid(wordCount);
    if (!parser.parse(parseArgs)) {
        // Asked for JSON, a usage error still gets its document.
        out.setJson(args.mid(wordCount).contains(QStringLiteral("--json")));
        out.error(QStringLiteral("%1: %2 (see 'splinecell-cli %1 --help')").arg(name, parser.errorText()));
        out.progress(usageLine(parser, name) + QLatin1Char('\n'));
        out.finish(kExitUsage);
        return kExitUsage;
    }
    if (parser.isSet(help)) {
        std::fputs(helpText(parser, name).toLocal8Bit().constData(), stdout);
        return kExitOk;
    }
    out.setJson(parser.isSet(json));
    const int code = command->run(parser, parser.positionalArguments(), out);
    // Every usage error, the command's own included, ends with how the command is called.
    if (code == kExitUsage)
        out.progress(usageLine(parser, name) + QLatin1Char('\n'));
    out.finish(code);
    return code;
}

} // namespace sc::core::cli
