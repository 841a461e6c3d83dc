#include "ui/GuiApplication.h"

#include "core/access/AccessControl.h"
#include "core/cli/ExitCode.h"
#include "core/storage/Database.h"
#include "ui/MainWindow.h"
#include "ui/PanelCatalogue.h"
#include "ui/ScreenshotRenderer.h"

#include "core/session/CellSession.h"

#include "splinecell/Version.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QIcon>
#include <QMessageBox>
#include <QTemporaryDir>

#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <optional>

namespace sc::ui {

using core::cli::kExitFailure;
using core::cli::kExitOk;
using core::cli::kExitUsage;

namespace {

bool hasAnyArgument(int argc, char **argv, std::initializer_list<const char *> names)
{
    for (int i = 1; i < argc; ++i)
        for (const char *name : names)
            if (std::strcmp(argv[i], name) == 0)
                return true;
    return false;
}

int runWithParser(const QStringList &arguments);

} // namespace

void GuiApplication::setApplicationIdentity()
{
    QCoreApplication::setApplicationName(QString::fromLatin1(sc::kApplicationName));
    QCoreApplication::setOrganizationName(QString::fromLatin1(sc::kOrganisationName));
    QCoreApplication::setOrganizationDomain(QString::fromLatin1(sc::kOrganisationDomain));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(sc::kVersion));
}

int GuiApplication::run(int &argc, char **argv)
{
    if (hasAnyArgument(argc, argv, {"--help", "-h", "--help-all", "--version", "-v"})) {
        // No window is needed to answer these, so they work without a display.
        QCoreApplication app(argc, argv);
        setApplicationIdentity();
        return runWithParser(QCoreApplication::arguments());
    }
    // The screenshot mode needs no screen: fall back to the offscreen platform when there is no
    // display and no platform was chosen.
    if (hasAnyArgument(argc, argv, {"--screenshots"}) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")
        && qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");

    QApplication app(argc, argv);
    setApplicationIdentity();
    QApplication::setDesktopFileName(QString::fromLatin1(sc::kDesktopId));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/splinecell/icons/splinecell.svg")));
    return runWithParser(QApplication::arguments());
}

namespace {

int runWithParser(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("SplineCell — calibration, simulation and learning control of a robotic splined "
                       "shaft-hole assembly cell. Headless use: splinecell-cli."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption dbOption(
        QStringLiteral("db"),
        QStringLiteral("SQLite database file (default: %1).").arg(core::storage::Database::defaultPath()),
        QStringLiteral("FILE"));
    const QCommandLineOption screenshotsOption(
        QStringLiteral("screenshots"),
        QStringLiteral("Render every panel to DIR/NN-panel.png and exit (on a scratch database unless "
                       "--db is given)."),
        QStringLiteral("DIR"));
    parser.addOption(dbOption);
    parser.addOption(screenshotsOption);
    if (!parser.parse(arguments)) {
        std::fprintf(stderr, "splinecell: %s\n", qPrintable(parser.errorText()));
        return kExitUsage;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return kExitOk;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        std::printf("splinecell %s (Qt %s)\n", sc::kVersion, qVersion());
        return kExitOk;
    }
    if (!parser.positionalArguments().isEmpty()) {
        std::fprintf(stderr, "splinecell: unexpected argument '%s'\n",
                     qPrintable(parser.positionalArguments().first()));
        return kExitUsage;
    }

    // The screenshot mode runs a batch and records tuning samples: with no --db it does so in a
    // scratch database, never in the user's own (removed when the program ends).
    std::optional<QTemporaryDir> scratch;
    QString dbPath = parser.isSet(dbOption) ? parser.value(dbOption) : core::storage::Database::defaultPath();
    if (parser.isSet(screenshotsOption) && !parser.isSet(dbOption)) {
        scratch.emplace(QDir::temp().filePath(QStringLiteral("splinecell-screenshots-XXXXXX")));
        if (!scratch->isValid()) {
            std::fprintf(stderr, "splinecell: cannot create a scratch database folder: %s\n",
                         qPrintable(scratch->errorString()));
            return kExitFailure;
        }
        dbPath = scratch->filePath(QStringLiteral("splinecell.db"));
    }
    auto db = core::storage::Database::open(dbPath);
    if (!db) {
        const QString message = db.error().toString();
        std::fprintf(stderr, "splinecell: %s\n", qPrintable(message));
        if (!parser.isSet(screenshotsOption))
            QMessageBox::critical(nullptr, QStringLiteral("SplineCell"),
                                  QStringLiteral("SplineCell cannot use its database:\n\n%1\n\n"
                                                 "The file was left as it is. Choose another with --db FILE.")
                                      .arg(message));
        return kExitFailure;
    }

    AppContext context;
    context.database = db->get();
    context.databasePath = (*db)->path();

    core::access::AccessControl access(context.databasePath);
    context.access = &access;

    // The cell worker on its own thread, on the simulated cell by default (DESIGN.md). It opens
    // its own connection to the same database file.
    core::session::CellSession::Options cellOptions;
    cellOptions.databasePath = context.databasePath;
    core::session::CellSession cell(cellOptions);
    context.cell = &cell;

    int code = kExitOk;
    {
        MainWindow window(context, PanelCatalogue::create(context));
        if (parser.isSet(screenshotsOption)) {
            auto files = ScreenshotRenderer::render(window, parser.value(screenshotsOption));
            if (!files) {
                std::fprintf(stderr, "splinecell: %s\n", qPrintable(files.error().toString()));
                code = kExitFailure;
            } else {
                for (const QString &f : *files)
                    std::printf("%s\n", qPrintable(f));
            }
        } else {
            window.show();
            code = QApplication::exec();
        }
    }
    return code;
}

} // namespace

} // namespace sc::ui
