// splinecell-cli: the headless SplineCell. Everything lives in core; this only starts it.
#include "core/cli/CliApplication.h"
#include "core/cli/CommandCatalogue.h"

#include "splinecell/Version.h"

#include <QCoreApplication>

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QString::fromLatin1(sc::kApplicationName));
    QCoreApplication::setOrganizationName(QString::fromLatin1(sc::kOrganisationName));
    QCoreApplication::setOrganizationDomain(QString::fromLatin1(sc::kOrganisationDomain));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(sc::kVersion));

    sc::core::cli::CliOutput out;
    sc::core::cli::CliApplication cli(sc::core::cli::CommandCatalogue::all());
    return cli.run(QCoreApplication::arguments(), out);
}
