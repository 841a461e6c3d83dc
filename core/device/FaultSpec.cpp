#include "core/device/FaultSpec.h"

#include <QStringList>

#include <limits>

namespace sc::core::device {

namespace {

calibration::Error specError(const QString &text, const QString &field, const QString &message)
{
    return calibration::makeError(QStringLiteral("fault '%1': %2").arg(text, message),
                                  QStringLiteral("--fault"), 0, field);
}

} // namespace

bool FaultSpec::hits(std::uint64_t u) const
{
    switch (trigger) {
    case Trigger::Next:
        return false;
    case Trigger::At:
        return u >= unit && u - unit < count;
    case Trigger::Every:
        return u >= unit && (u % unit) < count;
    }
    return false;
}

QString FaultSpec::kindName(Kind kind)
{
    switch (kind) {
    case Kind::Drop:
        return QStringLiteral("drop");
    case Kind::Garbage:
        return QStringLiteral("garbage");
    case Kind::Corrupt:
        return QStringLiteral("corrupt");
    case Kind::Duplicate:
        return QStringLiteral("duplicate");
    case Kind::Stall:
        return QStringLiteral("stall");
    case Kind::Disconnect:
        return QStringLiteral("disconnect");
    }
    return {};
}

QString FaultSpec::linkName(Link link)
{
    return link == Link::Robot ? QStringLiteral("robot") : QStringLiteral("sensor");
}

Expected<FaultSpec> FaultSpec::parse(const QString &input)
{
    const QString text = input.trimmed();
    FaultSpec spec;
    spec.text = text;
    const QStringList parts = text.split(QLatin1Char(':'));
    if (text.isEmpty() || parts.size() < 2 || parts.size() > 3)
        return specError(
            text, {}, QStringLiteral("expected KIND:LINK[:PARAM=N,...], e.g. drop:robot:after=20,count=5"));

    static const Kind kKinds[]
        = {Kind::Drop, Kind::Garbage, Kind::Corrupt, Kind::Duplicate, Kind::Stall, Kind::Disconnect};
    bool kindFound = false;
    for (Kind k : kKinds) {
        if (parts[0].trimmed() == kindName(k)) {
            spec.kind = k;
            kindFound = true;
        }
    }
    if (!kindFound)
        return specError(
            text, QStringLiteral("kind"),
            QStringLiteral("unknown kind '%1' (drop, garbage, corrupt, duplicate, stall, disconnect)")
                .arg(parts[0].trimmed()));
    const QString link = parts[1].trimmed();
    if (link == QLatin1String("robot"))
        spec.link = Link::Robot;
    else if (link == QLatin1String("sensor"))
        spec.link = Link::Sensor;
    else
        return specError(text, QStringLiteral("link"),
                         QStringLiteral("unknown link '%1' (robot, sensor)").arg(link));
    if (spec.kind == Kind::Duplicate && spec.link == Link::Robot)
        return specError(
            text, QStringLiteral("kind"),
            QStringLiteral("duplicate applies to the sensor only (the robot's answers carry no sequence)"));

    bool haveCount = false;
    if (parts.size() == 3) {
        const QStringList params = parts[2].split(QLatin1Char(','));
        for (const QString &raw : params) {
            const QString param = raw.trimmed();
            const auto eq = param.indexOf(QLatin1Char('='));
            if (eq <= 0)
                return specError(text, param, QStringLiteral("expected NAME=N, got '%1'").arg(param));
            const QString name = param.left(eq).trimmed();
            const QString value = param.mid(eq + 1).trimmed();
            bool ok = false;
            const qulonglong n = value.toULongLong(&ok);
            if (!ok || n == 0)
                return specError(text, name,
                                 QStringLiteral("expected a positive integer, got '%1'").arg(value));
            const bool intParam = name == QLatin1String("bytes") || name == QLatin1String("ms");
            if (intParam && n > static_cast<qulonglong>(std::numeric_limits<int>::max()))
                return specError(text, name, QStringLiteral("%1 is too large").arg(value));
            auto setTrigger = [&](Trigger t, std::uint64_t u) -> bool {
                if (spec.trigger != Trigger::Next)
                    return false;
                spec.trigger = t;
                spec.unit = u;
                return true;
            };
            if (name == QLatin1String("at") || name == QLatin1String("after")
                || name == QLatin1String("every")) {
                const Trigger t = name == QLatin1String("every") ? Trigger::Every : Trigger::At;
                const std::uint64_t u = name == QLatin1String("after") ? n + 1 : n;
                if (!setTrigger(t, u))
                    return specError(text, name, QStringLiteral("only one of at, after, every may be given"));
            } else if (name == QLatin1String("count")) {
                spec.count = n;
                haveCount = true;
            } else if (name == QLatin1String("bytes")) {
                if (spec.kind != Kind::Drop && spec.kind != Kind::Garbage)
                    return specError(text, name, QStringLiteral("bytes applies to drop and garbage only"));
                spec.bytes = static_cast<int>(n);
            } else if (name == QLatin1String("ms")) {
                if (spec.kind != Kind::Stall && spec.kind != Kind::Disconnect)
                    return specError(text, name, QStringLiteral("ms applies to stall and disconnect only"));
                spec.ms = static_cast<int>(n);
            } else {
                return specError(
                    text, name,
                    QStringLiteral("unknown parameter '%1' (at, after, every, count, bytes, ms)").arg(name));
            }
        }
    }
    if (spec.kind == Kind::Stall && spec.ms < 0)
        return specError(text, QStringLiteral("ms"),
                         QStringLiteral("stall needs ms=N, the length of the silence"));
    if (spec.trigger == Trigger::Every && haveCount && spec.count >= spec.unit)
        return specError(
            text, QStringLiteral("count"),
            QStringLiteral("count=%1 must be smaller than every=%2").arg(spec.count).arg(spec.unit));
    return spec;
}

Expected<std::vector<FaultSpec>> FaultSpec::parseList(const QString &text)
{
    std::vector<FaultSpec> out;
    int index = 0;
    for (const QString &part : text.split(QLatin1Char(';'))) {
        if (part.trimmed().isEmpty())
            continue;
        ++index;
        auto spec = parse(part);
        if (!spec) {
            auto error = spec.error();
            error.line = index;
            return error;
        }
        out.push_back(*spec);
    }
    return out;
}

} // namespace sc::core::device
