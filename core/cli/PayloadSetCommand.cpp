#include "core/cli/PayloadSetCommand.h"

#include "calibration/Units.h"
#include "core/cli/CliCredentials.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/cli/PayloadJson.h"
#include "core/live/TareStore.h"

#include <cmath>

namespace sc::core::cli {

using calibration::makeError;
using live::PayloadCompensation;

void PayloadSetCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption({QStringLiteral("mass"),
                      QStringLiteral("Mass of what hangs below the sensor (gripper, shaft), kg, in [0, %1).")
                          .arg(PayloadCompensation::kMaxMassKg),
                      QStringLiteral("KG")});
    parser.addOption({QStringLiteral("com"),
                      QStringLiteral("Its centre of mass in the sensor frame, mm, as X,Y,Z (Z negative: "
                                     "below the sensor), each within ±%1 mm.")
                          .arg(calibration::units::toMm(PayloadCompensation::kMaxComDistanceM)),
                      QStringLiteral("X,Y,Z")});
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

calibration::Expected<live::Payload> PayloadSetCommand::parse(const QString &massText, const QString &comText)
{
    live::Payload p;
    bool ok = false;
    p.massKg = massText.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(p.massKg))
        return makeError(QStringLiteral("--mass must be a number of kg, got '%1'").arg(massText), {}, 0,
                         QStringLiteral("mass"));
    if (p.massKg < 0.0 || p.massKg >= PayloadCompensation::kMaxMassKg)
        return makeError(QStringLiteral("--mass must be at least 0 and below %1 kg, got %2")
                             .arg(PayloadCompensation::kMaxMassKg)
                             .arg(p.massKg),
                         {}, 0, QStringLiteral("mass"));
    const QStringList parts = comText.split(QLatin1Char(','));
    if (parts.size() != 3)
        return makeError(QStringLiteral("--com must be three numbers X,Y,Z in mm, got '%1'").arg(comText), {},
                         0, QStringLiteral("com"));
    const double maxMm = calibration::units::toMm(PayloadCompensation::kMaxComDistanceM);
    double *components[3] = {&p.comX, &p.comY, &p.comZ};
    const char *names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        const QString field = QStringLiteral("com %1").arg(QLatin1String(names[i]));
        const double mm = parts[i].trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(mm))
            return makeError(QStringLiteral("--com %1 must be a number of mm, got '%2'")
                                 .arg(QLatin1String(names[i]), parts[i]),
                             {}, 0, field);
        if (std::abs(mm) > maxMm)
            return makeError(QStringLiteral("--com %1 must be within ±%2 mm of the sensor, got %3")
                                 .arg(QLatin1String(names[i]))
                                 .arg(maxMm)
                                 .arg(mm),
                             {}, 0, field);
        *components[i] = calibration::units::mm(mm);
    }
    if (auto valid = PayloadCompensation::create(p); !valid)
        return valid.error();
    return p;
}

int PayloadSetCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("payload set: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    for (const QString &option : {QStringLiteral("mass"), QStringLiteral("com")}) {
        if (!parser.isSet(option)) {
            out.error(QStringLiteral("payload set: --%1 is required").arg(option));
            return kExitUsage;
        }
    }
    auto payload = parse(parser.value(QStringLiteral("mass")), parser.value(QStringLiteral("com")));
    if (!payload) {
        out.error(QStringLiteral("payload set: %1").arg(payload.error().toString()));
        return kExitUsage;
    }
    auto signedIn = CliCredentials::openAndSignIn(parser, out);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    auto saved = live::TareStore(*db).savePayload(*payload, session);
    if (!saved) {
        out.error(QStringLiteral("payload set: %1").arg(saved.error().toString()));
        return kExitFailure;
    }
    if (out.json()) {
        QJsonObject o;
        o.insert(QStringLiteral("database"), db->path());
        o.insert(QStringLiteral("payload"), PayloadJson::toJson(*saved));
        out.document(o);
    } else {
        out.text(QStringLiteral("payload saved: %1 (by %2); tare again so that the stored bias is the "
                                "sensor's offset alone")
                     .arg(live::TareStore::describePayload(saved->payload), saved->savedBy));
    }
    return kExitOk;
}

} // namespace sc::core::cli
