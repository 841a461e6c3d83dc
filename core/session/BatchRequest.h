#pragma once

#include <QMetaType>
#include <QString>

#include <cstdint>

namespace sc::core::session {

/**
 * @brief A batch of assemblies to run: how many, on which seeded parts, with which strategy.
 */
struct BatchRequest
{
    int assemblies = 10; ///< 0: until stopped
    std::uint64_t seed = 1; ///< seed of the parts' initial errors (same seed = same parts)
    QString strategy = QStringLiteral("learned"); ///< "learned" or "fixed"
    QString part = QStringLiteral("spline"); ///< "spline" or "plain"
    bool fresh = false; ///< start from an empty experience database (engineer)
};

} // namespace sc::core::session

Q_DECLARE_METATYPE(sc::core::session::BatchRequest)
