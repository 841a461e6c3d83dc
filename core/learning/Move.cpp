#include "core/learning/Move.h"

#include "core/learning/TuningProfile.h"

#include <array>

namespace sc::core::learning {

namespace {

constexpr std::array<const char *, kMoveKindCount> kBaseNames {
    "none", "+X", "-X", "+Y", "-Y", "+T", "-T", "+Z", "-Z", "approach", "free-insert"};

} // namespace

std::optional<Move> Move::fromCode(int code)
{
    if (code < 0 || code > 0xFF)
        return std::nullopt;
    const Move m(static_cast<MoveKind>(code >> 4), code & 0x0F);
    if (!m.isValid())
        return std::nullopt;
    return m;
}

bool Move::isValid() const
{
    const auto k = static_cast<int>(kind);
    if (k <= 0 || k >= kMoveKindCount)
        return false;
    if (isGuarded())
        return steps == 1;
    return steps >= 1 && steps <= kMaxSteps;
}

bool Move::isTranslation() const
{
    return kind == MoveKind::PlusX || kind == MoveKind::MinusX || kind == MoveKind::PlusY
        || kind == MoveKind::MinusY;
}

bool Move::isRotation() const
{
    return kind == MoveKind::PlusTheta || kind == MoveKind::MinusTheta;
}

bool Move::isAxial() const
{
    return kind == MoveKind::InsertZ || kind == MoveKind::RetractZ;
}

bool Move::isGuarded() const
{
    return kind == MoveKind::GuardedApproach || kind == MoveKind::GuardedInsert;
}

Move Move::opposite() const
{
    switch (kind) {
    case MoveKind::PlusX:
        return {MoveKind::MinusX, steps};
    case MoveKind::MinusX:
        return {MoveKind::PlusX, steps};
    case MoveKind::PlusY:
        return {MoveKind::MinusY, steps};
    case MoveKind::MinusY:
        return {MoveKind::PlusY, steps};
    case MoveKind::PlusTheta:
        return {MoveKind::MinusTheta, steps};
    case MoveKind::MinusTheta:
        return {MoveKind::PlusTheta, steps};
    case MoveKind::InsertZ:
        return {MoveKind::RetractZ, steps};
    case MoveKind::RetractZ:
        return {MoveKind::InsertZ, steps};
    case MoveKind::None:
    case MoveKind::GuardedApproach:
    case MoveKind::GuardedInsert:
        break;
    }
    return *this;
}

cell::Pose Move::delta(const Increments &inc) const
{
    cell::Pose d;
    const double n = steps;
    switch (kind) {
    case MoveKind::PlusX:
        d.x = n * inc.xy;
        break;
    case MoveKind::MinusX:
        d.x = -n * inc.xy;
        break;
    case MoveKind::PlusY:
        d.y = n * inc.xy;
        break;
    case MoveKind::MinusY:
        d.y = -n * inc.xy;
        break;
    case MoveKind::PlusTheta:
        d.theta = n * inc.theta;
        break;
    case MoveKind::MinusTheta:
        d.theta = -n * inc.theta;
        break;
    case MoveKind::InsertZ:
        d.z = -n * inc.z; // z is up positive (Pose); inserting goes down
        break;
    case MoveKind::RetractZ:
        d.z = n * inc.z;
        break;
    case MoveKind::None:
    case MoveKind::GuardedApproach:
    case MoveKind::GuardedInsert:
        break;
    }
    return d;
}

QString Move::name() const
{
    const auto k = static_cast<int>(kind);
    QString out = QString::fromLatin1(k >= 0 && k < kMoveKindCount ? kBaseNames[static_cast<std::size_t>(k)]
                                                                   : "invalid");
    if (steps != 1 && !isGuarded())
        out += QStringLiteral("×%1").arg(steps);
    return out;
}

std::optional<Move> Move::parse(const QString &text)
{
    QString base = text.trimmed();
    int steps = 1;
    qsizetype at = base.indexOf(QChar(0x00D7));
    if (at < 0)
        at = base.indexOf(QLatin1Char('x'), 1);
    if (at > 0) {
        bool ok = false;
        steps = base.mid(at + 1).toInt(&ok);
        if (!ok)
            return std::nullopt;
        base = base.left(at);
    }
    for (int k = 1; k < kMoveKindCount; ++k) {
        if (base == QLatin1String(kBaseNames[static_cast<std::size_t>(k)])) {
            const Move m(static_cast<MoveKind>(k), steps);
            if (m.isValid())
                return m;
            return std::nullopt;
        }
    }
    return std::nullopt;
}

} // namespace sc::core::learning
