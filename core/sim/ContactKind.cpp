#include "core/sim/ContactKind.h"

namespace sc::core::sim {

QString contactKindName(ContactKind kind)
{
    switch (kind) {
    case ContactKind::Free:
        return QStringLiteral("free");
    case ContactKind::Face:
        return QStringLiteral("face");
    case ContactKind::Chamfer:
        return QStringLiteral("chamfer");
    case ContactKind::OnePoint:
        return QStringLiteral("one_point");
    case ContactKind::TwoPoint:
        return QStringLiteral("two_point");
    case ContactKind::Teeth:
        return QStringLiteral("teeth");
    case ContactKind::Bottom:
        return QStringLiteral("bottom");
    case ContactKind::Wedged:
        return QStringLiteral("wedged");
    }
    return QStringLiteral("free");
}

} // namespace sc::core::sim
