#include "calibration/AtiCalibrationFile.h"

#include <Eigen/LU>

#include <QFile>
#include <QRegularExpression>
#include <QSaveFile>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include <cmath>

namespace sc::calibration {

namespace {

const std::array<QString, 6> kAtiAxes {QStringLiteral("Fx"), QStringLiteral("Fy"), QStringLiteral("Fz"),
                                       QStringLiteral("Tx"), QStringLiteral("Ty"), QStringLiteral("Tz")};

int axisIndex(const QString &name)
{
    for (std::size_t i = 0; i < kAtiAxes.size(); ++i)
        if (kAtiAxes[i] == name)
            return static_cast<int>(i);
    return -1;
}

struct AxisRow
{
    bool present = false;
    std::array<double, 6> values {};
    double max = 0.0;
    double scale = 0.0;
    bool hasScale = false;
};

Expected<double> attrNumber(const QXmlStreamAttributes &a, const QString &name, const QString &source,
                            int line, const QString &element, bool required)
{
    if (!a.hasAttribute(name)) {
        if (required)
            return makeError(QStringLiteral("<%1> has no %2 attribute").arg(element, name), source, line,
                             name);
        return 0.0;
    }
    bool ok = false;
    const double v = a.value(name).toString().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return makeError(
            QStringLiteral("<%1> %2=\"%3\" is not a number").arg(element, name, a.value(name).toString()),
            source, line, name);
    return v;
}

QString formatValues(const Matrix6 &m, int row)
{
    QString out;
    for (int c = 0; c < 6; ++c)
        out += QStringLiteral(" %1").arg(m(row, c), 12, 'g', 10);
    return out + QLatin1Char(' ');
}

} // namespace

Expected<AtiCalibration> AtiCalibrationFile::readFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot read: ") + file.errorString(), path);
    return parse(file.readAll(), path);
}

Expected<AtiCalibration> AtiCalibrationFile::parse(const QByteArray &xml, const QString &source)
{
    QXmlStreamReader r(xml);
    AtiCalibration cal;
    std::array<AxisRow, 6> user {};
    std::array<AxisRow, 6> basic {};
    bool sawSensor = false;
    bool sawCalibration = false;
    bool inCalibration = false;
    int calibrationLine = 0;
    int depth = 0;
    while (!r.atEnd()) {
        const auto token = r.readNext();
        const int line = static_cast<int>(r.lineNumber());
        if (token == QXmlStreamReader::StartElement) {
            ++depth;
            const QString name = r.name().toString();
            const QXmlStreamAttributes a = r.attributes();
            if (depth == 1) {
                if (name != QLatin1String("FTSensor"))
                    return makeError(
                        QStringLiteral("is not an ATI calibration file: the root element is <%1>, not "
                                       "<FTSensor>")
                            .arg(name),
                        source, line);
                sawSensor = true;
                cal.serial = a.value(QStringLiteral("Serial")).toString();
                cal.bodyStyle = a.value(QStringLiteral("BodyStyle")).toString();
                cal.family = a.value(QStringLiteral("Family")).toString();
                cal.calFileVersion = a.value(QStringLiteral("CalFileVersion")).toString();
                if (a.hasAttribute(QStringLiteral("NumGages"))) {
                    bool ok = false;
                    cal.numGages = a.value(QStringLiteral("NumGages")).toInt(&ok);
                    if (!ok)
                        return makeError(QStringLiteral("<FTSensor> NumGages is not a whole number"), source,
                                         line, QStringLiteral("NumGages"));
                    if (cal.numGages != 6)
                        return makeError(
                            QStringLiteral("<FTSensor> has %1 gauges; SplineCell's sensor has 6 elements")
                                .arg(cal.numGages),
                            source, line, QStringLiteral("NumGages"));
                }
            } else if (name == QLatin1String("Calibration") && depth == 2) {
                if (sawCalibration) {
                    // Several calibrations in one file: SplineCell uses the first one.
                    r.skipCurrentElement();
                    --depth;
                    continue;
                }
                sawCalibration = true;
                inCalibration = true;
                calibrationLine = line;
                cal.partNumber = a.value(QStringLiteral("PartNumber")).toString();
                cal.calDate = a.value(QStringLiteral("CalDate")).toString();
                for (const auto &[attr, target, check] :
                     {std::tuple {QStringLiteral("ForceUnits"), &cal.forceUnits,
                                  &AtiCalibration::forceFactor},
                      std::tuple {QStringLiteral("TorqueUnits"), &cal.torqueUnits,
                                  &AtiCalibration::torqueFactor},
                      std::tuple {QStringLiteral("DistUnits"), &cal.distUnits,
                                  &AtiCalibration::distanceFactor}}) {
                    if (!a.hasAttribute(attr))
                        return makeError(QStringLiteral("<Calibration> has no %1 attribute").arg(attr),
                                         source, line, attr);
                    *target = a.value(attr).toString().trimmed();
                    if (!check(*target))
                        return makeError(
                            QStringLiteral("<Calibration> %1=\"%2\" is not a unit SplineCell knows")
                                .arg(attr, *target),
                            source, line, attr);
                }
            } else if (inCalibration && depth == 3
                       && (name == QLatin1String("UserAxis") || name == QLatin1String("Axis"))) {
                const QString axisName = a.value(QStringLiteral("Name")).toString();
                const int idx = axisIndex(axisName);
                if (idx < 0)
                    return makeError(QStringLiteral("<%1> Name=\"%2\" is not one of Fx, Fy, Fz, Tx, Ty, Tz")
                                         .arg(name, axisName),
                                     source, line, QStringLiteral("Name"));
                AxisRow &row
                    = (name == QLatin1String("UserAxis") ? user : basic)[static_cast<std::size_t>(idx)];
                if (row.present)
                    return makeError(QStringLiteral("<%1 Name=\"%2\"> appears twice").arg(name, axisName),
                                     source, line, QStringLiteral("Name"));
                row.present = true;
                if (!a.hasAttribute(QStringLiteral("values")))
                    return makeError(QStringLiteral("<%1 Name=\"%2\"> has no values").arg(name, axisName),
                                     source, line, QStringLiteral("values"));
                static const QRegularExpression ws(QStringLiteral("\\s+"));
                const QStringList parts
                    = a.value(QStringLiteral("values")).toString().split(ws, Qt::SkipEmptyParts);
                if (parts.size() != cal.numGages)
                    return makeError(
                        QStringLiteral("<%1 Name=\"%2\"> values has %3 numbers; expected %4 (NumGages)")
                            .arg(name, axisName)
                            .arg(parts.size())
                            .arg(cal.numGages),
                        source, line, QStringLiteral("values"));
                for (int i = 0; i < parts.size(); ++i) {
                    bool ok = false;
                    const double v = parts.at(i).toDouble(&ok);
                    if (!ok || !std::isfinite(v))
                        return makeError(QStringLiteral("<%1 Name=\"%2\"> value %3 '%4' is not a number")
                                             .arg(name, axisName)
                                             .arg(i + 1)
                                             .arg(parts.at(i)),
                                         source, line, QStringLiteral("values"));
                    row.values[static_cast<std::size_t>(i)] = v;
                }
                auto mx = attrNumber(a, QStringLiteral("max"), source, line, name,
                                     name == QLatin1String("UserAxis"));
                if (!mx)
                    return mx.error();
                if (a.hasAttribute(QStringLiteral("max")) && !(*mx > 0.0)) // a rated range is a magnitude
                    return makeError(QStringLiteral("<%1 Name=\"%2\"> max=\"%3\" must be greater than 0")
                                         .arg(name, axisName, a.value(QStringLiteral("max")).toString()),
                                     source, line, QStringLiteral("max"));
                row.max = *mx;
                if (a.hasAttribute(QStringLiteral("scale"))) {
                    auto sc = attrNumber(a, QStringLiteral("scale"), source, line, name, true);
                    if (!sc)
                        return sc.error();
                    if (*sc == 0.0)
                        return makeError(QStringLiteral("<Axis Name=\"%1\"> scale is zero").arg(axisName),
                                         source, line, QStringLiteral("scale"));
                    row.scale = *sc;
                    row.hasScale = true;
                }
            } else if (inCalibration && depth == 3 && name == QLatin1String("BasicTransform")) {
                std::array<double, 6> t {};
                const std::array<QString, 6> keys {QStringLiteral("Dx"), QStringLiteral("Dy"),
                                                   QStringLiteral("Dz"), QStringLiteral("Rx"),
                                                   QStringLiteral("Ry"), QStringLiteral("Rz")};
                for (std::size_t i = 0; i < 6; ++i) {
                    auto v = attrNumber(a, keys[i], source, line, name, false);
                    if (!v)
                        return v.error();
                    t[i] = *v;
                }
                cal.basicTransform = t;
            }
        } else if (token == QXmlStreamReader::EndElement) {
            if (depth == 2 && r.name() == QLatin1String("Calibration"))
                inCalibration = false;
            --depth;
        }
    }
    if (r.hasError())
        return makeError(QStringLiteral("is not well-formed XML: %1 (column %2)")
                             .arg(r.errorString())
                             .arg(r.columnNumber()),
                         source, static_cast<int>(r.lineNumber()));
    if (!sawSensor)
        return makeError(QStringLiteral("is not an ATI calibration file: no <FTSensor> element"), source);
    if (!sawCalibration)
        return makeError(QStringLiteral("has no <Calibration> element"), source);

    int userCount = 0;
    int basicCount = 0;
    for (std::size_t i = 0; i < 6; ++i) {
        userCount += user[i].present ? 1 : 0;
        basicCount += basic[i].present && basic[i].hasScale ? 1 : 0;
    }
    if (userCount > 0) {
        for (std::size_t i = 0; i < 6; ++i)
            if (!user[i].present)
                return makeError(QStringLiteral("<UserAxis Name=\"%1\"> is missing").arg(kAtiAxes[i]), source,
                                 calibrationLine, QStringLiteral("UserAxis"));
        for (int i = 0; i < 6; ++i) {
            for (int c = 0; c < 6; ++c)
                cal.matrix(i, c) = user[static_cast<std::size_t>(i)].values[static_cast<std::size_t>(c)];
            cal.max[static_cast<std::size_t>(i)] = user[static_cast<std::size_t>(i)].max;
        }
        cal.matrixSource = QStringLiteral("UserAxis");
    } else if (basicCount == 6) {
        // No UserAxis (older files): rows of Axis divided by their scale are the matrix in the
        // basic frame; the tool frame is the basic frame moved by -D (public tools' reading of
        // ATI's notes): T = [I 0; [p]x I], p = -D, converted from DistUnits·ForceUnits to TorqueUnits.
        Matrix6 b;
        for (int i = 0; i < 6; ++i) {
            const AxisRow &row = basic[static_cast<std::size_t>(i)];
            for (int c = 0; c < 6; ++c)
                b(i, c) = row.values[static_cast<std::size_t>(c)] / row.scale;
            cal.max[static_cast<std::size_t>(i)] = row.max;
        }
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        if (cal.basicTransform) {
            const auto &t = *cal.basicTransform;
            if (t[3] != 0.0 || t[4] != 0.0 || t[5] != 0.0)
                return makeError(
                    QStringLiteral("has only <Axis> rows and a rotating <BasicTransform>; SplineCell reads "
                                   "rotations only through <UserAxis>"),
                    source, calibrationLine, QStringLiteral("BasicTransform"));
            const double k = *AtiCalibration::distanceFactor(cal.distUnits)
                * *AtiCalibration::forceFactor(cal.forceUnits)
                / *AtiCalibration::torqueFactor(cal.torqueUnits);
            p = -k * Eigen::Vector3d(t[0], t[1], t[2]);
        }
        Eigen::Matrix3d px;
        px << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
        Matrix6 tr = Matrix6::Identity();
        tr.block<3, 3>(3, 0) = px;
        cal.matrix = tr * b;
        cal.matrixSource = QStringLiteral("Axis/scale with BasicTransform");
    } else {
        return makeError(
            QStringLiteral("<Calibration> has neither six <UserAxis> rows nor six <Axis> rows with scale"),
            source, calibrationLine, QStringLiteral("UserAxis"));
    }
    Eigen::FullPivLU<Matrix6> lu(cal.matrix);
    if (!lu.isInvertible())
        return makeError(QStringLiteral("the calibration matrix is singular (rank %1)").arg(lu.rank()),
                         source, calibrationLine);
    return cal;
}

QByteArray AtiCalibrationFile::write(const AtiCalibration &cal)
{
    QByteArray out;
    QXmlStreamWriter w(&out);
    w.setAutoFormatting(true);
    w.setAutoFormattingIndent(-1); // tabs, as ATI's files
    w.writeStartDocument();
    w.writeComment(
        QStringLiteral(" Written by SplineCell. The UserAxis rows are the calibration matrix: gauge "
                       "volts to Fx, Fy, Fz, Tx, Ty, Tz in the units below. "));
    w.writeStartElement(QStringLiteral("FTSensor"));
    w.writeAttribute(QStringLiteral("Serial"), cal.serial);
    w.writeAttribute(QStringLiteral("BodyStyle"), cal.bodyStyle);
    w.writeAttribute(QStringLiteral("Family"), cal.family);
    w.writeAttribute(QStringLiteral("NumGages"), QString::number(cal.numGages));
    w.writeAttribute(QStringLiteral("CalFileVersion"),
                     cal.calFileVersion.isEmpty() ? QStringLiteral("1.1") : cal.calFileVersion);
    w.writeStartElement(QStringLiteral("Calibration"));
    w.writeAttribute(QStringLiteral("PartNumber"), cal.partNumber);
    w.writeAttribute(QStringLiteral("CalDate"), cal.calDate);
    w.writeAttribute(QStringLiteral("ForceUnits"), cal.forceUnits);
    w.writeAttribute(QStringLiteral("TorqueUnits"), cal.torqueUnits);
    w.writeAttribute(QStringLiteral("DistUnits"), cal.distUnits);
    if (cal.basicTransform) {
        w.writeEmptyElement(QStringLiteral("BasicTransform"));
        const std::array<QString, 6> keys {QStringLiteral("Dx"), QStringLiteral("Dy"), QStringLiteral("Dz"),
                                           QStringLiteral("Rx"), QStringLiteral("Ry"), QStringLiteral("Rz")};
        for (std::size_t i = 0; i < 6; ++i)
            w.writeAttribute(keys[i], QString::number((*cal.basicTransform)[i], 'g', 10));
    }
    for (int i = 0; i < 6; ++i) {
        w.writeEmptyElement(QStringLiteral("UserAxis"));
        w.writeAttribute(QStringLiteral("Name"), kAtiAxes[static_cast<std::size_t>(i)]);
        w.writeAttribute(QStringLiteral("values"), formatValues(cal.matrix, i));
        w.writeAttribute(QStringLiteral("max"),
                         QString::number(cal.max[static_cast<std::size_t>(i)], 'g', 10));
    }
    w.writeEndElement();
    w.writeEndElement();
    w.writeEndDocument();
    return out;
}

Expected<void> AtiCalibrationFile::writeFile(const AtiCalibration &cal, const QString &path)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(QStringLiteral("cannot write: ") + file.errorString(), path);
    file.write(write(cal));
    if (!file.commit())
        return makeError(QStringLiteral("cannot write: ") + file.errorString(), path);
    return {};
}

CalibrationDocument AtiCalibrationFile::toDocument(const AtiCalibration &cal)
{
    CalibrationDocument d;
    d.sensorSerial = cal.serial;
    d.origin = QStringLiteral("ati-import");
    d.voltageMatrix = cal.siMatrix();
    d.axisMax = cal.siMax();
    d.date = QDateTime::fromString(cal.calDate, QStringLiteral("M/d/yyyy"));
    d.date.setTimeSpec(Qt::UTC);
    d.notes
        = QStringLiteral(
              "Imported from an ATI calibration file (%1; body %2, part %3, calibrated %4, units %5 / %6).")
              .arg(cal.matrixSource, cal.bodyStyle, cal.partNumber, cal.calDate, cal.forceUnits,
                   cal.torqueUnits);
    return d;
}

Expected<AtiCalibration> AtiCalibrationFile::fromDocument(const CalibrationDocument &doc, QString *warning)
{
    auto eff = doc.effectiveVoltageMatrix();
    if (!eff)
        return eff.error();
    AtiCalibration cal;
    cal.serial = doc.sensorSerial;
    cal.bodyStyle = QStringLiteral("SplineCell six-rod wrist sensor");
    cal.family = QStringLiteral("SplineCell");
    cal.partNumber = doc.geometry ? doc.geometry->name() : QString();
    cal.calDate = doc.date.isValid() ? doc.date.toUTC().toString(QStringLiteral("M/d/yyyy")) : QString();
    cal.forceUnits = QStringLiteral("N");
    cal.torqueUnits = QStringLiteral("N-m");
    cal.distUnits = QStringLiteral("m");
    cal.matrix = eff->first;
    cal.matrixSource = QStringLiteral("UserAxis");
    if (doc.axisMax) {
        cal.max = *doc.axisMax;
    } else if (doc.geometry && doc.geometry->elementLimitN() > 0.0 && doc.couplingMatrix) {
        if (auto range = CouplingMatrix(*doc.couplingMatrix).axisRange(doc.geometry->elementLimitN()))
            cal.max = *range;
    }
    if (warning) {
        warning->clear();
        if (eff->second.cwiseAbs().maxCoeff() > 0.0)
            *warning
                = QStringLiteral("the ATI format has no offset; the calibration's zero-load offset (from the "
                                 "element intercepts, up to %1 N or N·m) is left to the bias (tare)")
                      .arg(eff->second.cwiseAbs().maxCoeff(), 0, 'g', 4);
    }
    return cal;
}

} // namespace sc::calibration
