#include "core/cli/SimulateProbeCommand.h"

#include "calibration/Units.h"
#include "core/cli/ExitCode.h"
#include "core/sim/ProbeRun.h"

#include <QJsonObject>

#include <cmath>
#include <optional>

namespace sc::core::cli {

namespace {

using namespace sc::calibration::units;

/// Reads a number option; an error message (usage) when present but not a finite number, or
/// absent while required, or outside [lo, hi].
std::optional<double> number(const QCommandLineParser &parser, const QString &name, bool required, double lo,
                             double hi, double fallback, QString &error)
{
    if (!parser.isSet(name)) {
        if (required)
            error = QStringLiteral("simulate probe: --%1 is required").arg(name);
        return required ? std::nullopt : std::optional<double>(fallback);
    }
    bool ok = false;
    const double v = parser.value(name).toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        error = QStringLiteral("simulate probe: --%1 '%2' is not a number").arg(name, parser.value(name));
        return std::nullopt;
    }
    if (v < lo || v > hi) {
        error
            = QStringLiteral("simulate probe: --%1 %2 is outside [%3, %4]").arg(name).arg(v).arg(lo).arg(hi);
        return std::nullopt;
    }
    return v;
}

} // namespace

void SimulateProbeCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption({QStringLiteral("x-mm"),
                      QStringLiteral("Lateral offset of the shaft axis from the hole axis, X (mm)."),
                      QStringLiteral("X")});
    parser.addOption(
        {QStringLiteral("y-mm"), QStringLiteral("Lateral offset, Y (mm)."), QStringLiteral("Y")});
    parser.addOption({QStringLiteral("theta-deg"),
                      QStringLiteral("Spline phase error of the shaft (degrees)."), QStringLiteral("T")});
    parser.addOption(
        {QStringLiteral("depth-mm"),
         QStringLiteral("Commanded tip depth below the hole's top face (mm; negative: above it)."),
         QStringLiteral("D")});
    parser.addOption({QStringLiteral("part"),
                      QStringLiteral("spline (SAE 6B 7/8 in, default) or plain (Ø20 mm)."),
                      QStringLiteral("spline|plain"), QStringLiteral("spline")});
    parser.addOption({QStringLiteral("no-noise"), QStringLiteral("No element noise (quantisation stays).")});
    parser.addOption(
        {QStringLiteral("tilt-deg"),
         QStringLiteral("Shaft tilt relative to the hole axis, tip leaning toward +X (degrees, default 0)."),
         QStringLiteral("A")});
    parser.addOption({QStringLiteral("mu"), QStringLiteral("Coulomb friction coefficient (default 0.2)."),
                      QStringLiteral("MU")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Seed of the sensor noise (default 1)."),
                      QStringLiteral("S")});
}

int SimulateProbeCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("simulate probe: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    QString error;
    const auto x = number(parser, QStringLiteral("x-mm"), true, -20.0, 20.0, 0.0, error);
    const auto y = error.isEmpty() ? number(parser, QStringLiteral("y-mm"), true, -20.0, 20.0, 0.0, error)
                                   : std::nullopt;
    const auto t = error.isEmpty()
        ? number(parser, QStringLiteral("theta-deg"), true, -180.0, 180.0, 0.0, error)
        : std::nullopt;
    const auto d = error.isEmpty() ? number(parser, QStringLiteral("depth-mm"), true, -50.0, 40.0, 0.0, error)
                                   : std::nullopt;
    const auto tilt = error.isEmpty()
        ? number(parser, QStringLiteral("tilt-deg"), false, -3.0, 3.0, 0.0, error)
        : std::nullopt;
    const auto mu
        = error.isEmpty() ? number(parser, QStringLiteral("mu"), false, 0.0, 1.0, 0.2, error) : std::nullopt;
    const auto seed = error.isEmpty() ? number(parser, QStringLiteral("seed"), false, 0.0, 9.0e15, 1.0, error)
                                      : std::nullopt;
    if (!error.isEmpty()) {
        out.error(error);
        return kExitUsage;
    }
    const QString partName = parser.value(QStringLiteral("part"));
    sim::SimulatedCellConfig config;
    if (partName == QLatin1String("spline"))
        config.part = sim::PartProfile::spline();
    else if (partName == QLatin1String("plain"))
        config.part = sim::PartProfile::plain();
    else {
        out.error(
            QStringLiteral("simulate probe: --part must be 'spline' or 'plain', not '%1'").arg(partName));
        return kExitUsage;
    }
    config.part.frictionCoefficient = *mu;
    config.sensorNoise = !parser.isSet(QStringLiteral("no-noise"));
    config.robot.errorsEnabled = false; // the probe is the ideal pose: part and robot errors off
    config.errors.seed = static_cast<std::uint64_t>(*seed);
    config.errors.lateral = sim::PartErrorGenerator::Distribution::None;
    config.errors.phase = sim::PartErrorGenerator::Distribution::None;

    auto created = sim::SimulatedCell::create(config);
    if (!created) {
        out.error(created.error());
        return kExitFailure;
    }
    sim::SimulatedCell &cell = **created;
    sim::PartErrors parts;
    parts.tiltX = deg(*tilt);
    cell.setPartErrors(parts);

    auto probe = sim::ProbeRun::run(cell, {mm(*x), mm(*y), deg(*t), mm(*d)});
    if (!probe) {
        out.error(probe.error());
        return kExitFailure;
    }
    const calibration::Wrench &w = probe->wrench;
    const sim::PoseSolution &s = cell.solution();
    const double lateralMm = toMm(std::hypot(s.lateralX, s.lateralY));
    const double tiltDeg = toDeg(std::abs(s.tiltRad));
    const QString kind = sim::contactKindName(s.kind);

    if (out.json()) {
        // Every figure of the text below, in the units the text prints them in (named in the
        // key, as the options are); the wrench in N and N·m.
        QJsonObject wrench;
        for (std::size_t i = 0; i < calibration::Wrench::kAxes; ++i)
            wrench.insert(QString::fromLatin1(calibration::Wrench::kAxisNames[i]), w.v[i]);
        out.document(QJsonObject {{QStringLiteral("part"), config.part.name},
                                  {QStringLiteral("pose"),
                                   QJsonObject {{QStringLiteral("x_mm"), *x},
                                                {QStringLiteral("y_mm"), *y},
                                                {QStringLiteral("theta_deg"), *t},
                                                {QStringLiteral("depth_mm"), *d}}},
                                  {QStringLiteral("wrench"), wrench},
                                  {QStringLiteral("contact"), kind},
                                  {QStringLiteral("pcd"),
                                   QJsonObject {{QStringLiteral("lateral_mm"), lateralMm},
                                                {QStringLiteral("tilt_deg"), tiltDeg},
                                                {QStringLiteral("axial_mm"), toMm(s.axialM)},
                                                {QStringLiteral("torsion_deg"), toDeg(s.torsionRad)},
                                                {QStringLiteral("dislocated"), cell.dislocated()}}}});
    } else {
        out.text(QStringLiteral("part:      %1").arg(config.part.name));
        out.text(QStringLiteral("pose:      x %1 mm, y %2 mm, phase %3°, depth %4 mm")
                     .arg(*x)
                     .arg(*y)
                     .arg(*t)
                     .arg(*d));
        out.text(QStringLiteral("contact:   %1").arg(kind));
        out.text(QStringLiteral("force:     Fx %1  Fy %2  Fz %3 N")
                     .arg(w.fx(), 8, 'f', 3)
                     .arg(w.fy(), 8, 'f', 3)
                     .arg(w.fz(), 8, 'f', 3));
        out.text(QStringLiteral("moment:    Mx %1  My %2  Mz %3 N·m")
                     .arg(w.mx(), 8, 'f', 4)
                     .arg(w.my(), 8, 'f', 4)
                     .arg(w.mz(), 8, 'f', 4));
        out.text(QStringLiteral("PCD:       lateral %1 mm, tilt %2°, axial %3 mm, torsion %4°%5")
                     .arg(lateralMm, 0, 'f', 3)
                     .arg(tiltDeg, 0, 'f', 3)
                     .arg(toMm(s.axialM), 0, 'f', 3)
                     .arg(toDeg(s.torsionRad), 0, 'f', 2)
                     .arg(cell.dislocated() ? QStringLiteral(", DISLOCATED") : QString()));
        out.text(QStringLiteral("(frames and signs: core/sim/FRAMES.md; wrench = sensor on tool, tared)"));
    }
    return kExitOk;
}

} // namespace sc::core::cli
