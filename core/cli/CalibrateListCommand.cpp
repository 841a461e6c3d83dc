#include "core/cli/CalibrateListCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/storage/CalibrationStore.h"

#include <QJsonArray>

namespace sc::core::cli {

void CalibrateListCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption({QStringLiteral("serial"), QStringLiteral("Only this sensor's calibrations."),
                      QStringLiteral("SERIAL")});
    DatabaseOption::add(parser);
}

int CalibrateListCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("calibrate list: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                   DatabaseOption::needing(storage::CalibrationStore::migration().version,
                                                           QStringLiteral("calibration tables")));
    if (!db)
        return kExitFailure;
    storage::CalibrationStore store(*db);
    auto list = store.list(parser.value(QStringLiteral("serial")));
    if (!list) {
        out.error(list.error());
        return kExitFailure;
    }
    if (out.json()) {
        QJsonArray a;
        for (const auto &i : *list)
            a.append(QJsonObject {{QStringLiteral("id"), i.id},
                                  {QStringLiteral("sensor_serial"), i.sensorSerial},
                                  {QStringLiteral("version"), i.version},
                                  {QStringLiteral("accepted_at"), i.acceptedAt.toString(Qt::ISODate)},
                                  {QStringLiteral("accepted_by"), i.acceptedBy},
                                  {QStringLiteral("technician"), i.technician},
                                  {QStringLiteral("within_tolerance"), i.withinTolerance},
                                  {QStringLiteral("active"), i.active}});
        out.document({{QStringLiteral("calibrations"), a}, {QStringLiteral("database"), db->path()}});
    } else {
        if (list->empty())
            out.text(QStringLiteral("no calibrations stored in %1").arg(db->path()));
        for (const auto &i : *list)
            out.text(QStringLiteral("%1 %2  %3 v%4  accepted %5 by %6%7")
                         .arg(i.active ? QLatin1Char('*') : QLatin1Char(' '))
                         .arg(i.id, 4)
                         .arg(i.sensorSerial)
                         .arg(i.version)
                         .arg(i.acceptedAt.toString(Qt::ISODate), i.acceptedBy)
                         .arg(i.withinTolerance ? QString() : QStringLiteral("  (outside tolerance)")));
    }
    return kExitOk;
}

} // namespace sc::core::cli
