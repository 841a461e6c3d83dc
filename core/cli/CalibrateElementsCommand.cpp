#include "core/cli/CalibrateElementsCommand.h"

#include "calibration/CalibrationDocument.h"
#include "calibration/CalibrationReport.h"
#include "calibration/ElementCsvReader.h"
#include "calibration/ElementFitter.h"
#include "core/cli/ExitCode.h"

#include <QJsonArray>

namespace sc::core::cli {

using namespace sc::calibration;

namespace {

/// Parses "3,7" into rows; false on anything that is not a list of whole numbers.
bool parseRows(const QString &text, std::vector<int> &rows)
{
    for (const QString &part : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const int r = part.trimmed().toInt(&ok);
        if (!ok)
            return false;
        rows.push_back(r);
    }
    return true;
}

} // namespace

void CalibrateElementsCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(
        QStringLiteral("FILE.csv"),
        QStringLiteral("Element calibration CSV file(s) (see calibration/data/README.md)."),
        QStringLiteral("FILE.csv..."));
    parser.addOption({QStringLiteral("tolerance"),
                      QStringLiteral("Non-linearity tolerance, % of full-scale output (default 1)."),
                      QStringLiteral("PCT"), QStringLiteral("1")});
    parser.addOption(
        {QStringLiteral("outlier-threshold"),
         QStringLiteral("|Externally studentised residual| above which a row is an outlier (default: "
                        "Bonferroni critical t at 5 %)."),
         QStringLiteral("T")});
    parser.addOption(
        {QStringLiteral("exclude-outliers"), QStringLiteral("Refit each element without its flagged rows.")});
    parser.addOption({QStringLiteral("exclude"),
                      QStringLiteral("Rows (0-based) to leave out of every element's fit, e.g. 9,10."),
                      QStringLiteral("ROWS")});
    parser.addOption(
        {QStringLiteral("points"), QStringLiteral("Include every point with its residual in the JSON.")});
    parser.addOption(
        {QStringLiteral("strict"), QStringLiteral("Exit with 1 when an element fails the tolerance.")});
    parser.addOption({QStringLiteral("geometry"),
                      QStringLiteral("Sensor geometry JSON to put into the saved calibration."),
                      QStringLiteral("GEOMETRY.json")});
    parser.addOption({QStringLiteral("save"),
                      QStringLiteral("Save a calibration document (needs --geometry for a complete one)."),
                      QStringLiteral("CAL.json")});
    parser.addOption({QStringLiteral("serial"), QStringLiteral("Sensor serial for the saved calibration."),
                      QStringLiteral("SERIAL")});
    parser.addOption({QStringLiteral("technician"), QStringLiteral("Technician for the saved calibration."),
                      QStringLiteral("NAME")});
    parser.addOption({QStringLiteral("notes"), QStringLiteral("Notes for the saved calibration."),
                      QStringLiteral("TEXT")});
    parser.addOption({QStringLiteral("date"), QStringLiteral("Calibration date (ISO 8601; default: now)."),
                      QStringLiteral("DATE")});
}

int CalibrateElementsCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                                  CliOutput &out)
{
    if (positional.isEmpty()) {
        out.error(QStringLiteral("calibrate elements: expected FILE.csv (see --help)"));
        return kExitUsage;
    }
    FitOptions options;
    bool ok = false;
    options.tolerancePctFs = parser.value(QStringLiteral("tolerance")).toDouble(&ok);
    if (!ok || !(options.tolerancePctFs > 0.0)) {
        out.error(QStringLiteral("calibrate elements: --tolerance must be a positive percentage, not '%1'")
                      .arg(parser.value(QStringLiteral("tolerance"))));
        return kExitUsage;
    }
    if (parser.isSet(QStringLiteral("outlier-threshold"))) {
        options.outlierThreshold = parser.value(QStringLiteral("outlier-threshold")).toDouble(&ok);
        if (!ok || !(options.outlierThreshold > 0.0)) {
            out.error(QStringLiteral("calibrate elements: --outlier-threshold must be a positive number"));
            return kExitUsage;
        }
    }
    options.excludeOutliers = parser.isSet(QStringLiteral("exclude-outliers"));
    if (parser.isSet(QStringLiteral("exclude"))
        && !parseRows(parser.value(QStringLiteral("exclude")), options.excludeRows)) {
        out.error(QStringLiteral("calibrate elements: --exclude takes 0-based row numbers, e.g. 9,10"));
        return kExitUsage;
    }

    auto set = ElementCsvReader::readFiles(positional);
    if (!set) {
        out.error(set.error());
        return kExitFailure;
    }
    auto fits = ElementFitter::fitAll(*set, options);
    if (!fits) {
        out.error(fits.error());
        return kExitFailure;
    }

    QString saved;
    if (parser.isSet(QStringLiteral("save"))) {
        CalibrationDocument doc;
        doc.elements = *fits;
        doc.sensorSerial = parser.value(QStringLiteral("serial"));
        doc.technician = parser.value(QStringLiteral("technician"));
        doc.notes = parser.value(QStringLiteral("notes"));
        doc.origin = QStringLiteral("elements+geometry");
        doc.date = parser.isSet(QStringLiteral("date"))
            ? QDateTime::fromString(parser.value(QStringLiteral("date")), Qt::ISODate)
            : QDateTime::currentDateTimeUtc();
        if (!doc.date.isValid()) {
            out.error(QStringLiteral("calibrate elements: --date '%1' is not ISO 8601")
                          .arg(parser.value(QStringLiteral("date"))));
            return kExitUsage;
        }
        if (parser.isSet(QStringLiteral("geometry"))) {
            auto g = SensorGeometry::fromJsonFile(parser.value(QStringLiteral("geometry")));
            if (!g) {
                out.error(g.error());
                return kExitFailure;
            }
            doc.geometry = *g;
            doc.couplingMatrix = CouplingMatrix::fromGeometry(*g).matrix();
        } else {
            doc.origin = QStringLiteral("elements");
        }
        if (auto w = doc.saveFile(parser.value(QStringLiteral("save"))); !w) {
            out.error(w.error());
            return kExitFailure;
        }
        saved = parser.value(QStringLiteral("save"));
    }

    bool allWithin = true;
    for (const ElementFit &f : *fits)
        allWithin = allWithin && f.withinTolerance;
    if (out.json()) {
        QJsonObject o = CalibrationReport::elements(*fits, parser.isSet(QStringLiteral("points")));
        o.insert(QStringLiteral("source"), set->sourceFile);
        o.insert(QStringLiteral("load_unit"), set->declaredLoadUnit);
        o.insert(QStringLiteral("tolerance_pct_fs"), options.tolerancePctFs);
        if (!saved.isEmpty())
            o.insert(QStringLiteral("saved"), saved);
        out.document(o);
    } else {
        out.text(QStringLiteral("%1 (loads declared in %2)").arg(set->sourceFile, set->declaredLoadUnit));
        for (const QString &line : CalibrationReport::elementsText(*fits))
            out.text(line);
        if (!saved.isEmpty())
            out.text(QStringLiteral("saved %1").arg(saved));
    }
    return allWithin || !parser.isSet(QStringLiteral("strict")) ? kExitOk : kExitFailure;
}

} // namespace sc::core::cli
