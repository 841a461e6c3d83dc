#include "core/cli/PayloadJson.h"

#include "calibration/Units.h"

#include <QJsonArray>

namespace sc::core::cli {

QJsonObject PayloadJson::toJson(const live::PayloadRecord &record)
{
    using calibration::units::toMm;
    const live::Payload &p = record.payload;
    return {
        {QStringLiteral("id"), record.id},
        {QStringLiteral("mass_kg"), p.massKg},
        {QStringLiteral("com_mm"), QJsonArray {toMm(p.comX), toMm(p.comY), toMm(p.comZ)}},
        {QStringLiteral("saved_at"), record.savedAt.toString(Qt::ISODateWithMs)},
        {QStringLiteral("saved_by"), record.savedBy},
    };
}

} // namespace sc::core::cli
