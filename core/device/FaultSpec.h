#pragma once

#include "calibration/Expected.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace sc::core::device {

using calibration::Expected;

/**
 * @brief One fault the emulator injects, parsed from the `--fault` grammar:
 *
 *     SPEC    := FAULT { ';' FAULT }
 *     FAULT   := KIND ':' LINK [ ':' PARAM { ',' PARAM } ]
 *     KIND    := drop | garbage | corrupt | duplicate | stall | disconnect
 *     LINK    := robot | sensor
 *     PARAM   := at=N | after=N | every=N | count=N | bytes=N | ms=N      (N a positive integer)
 *
 * Units: the robot's unit is a command received from the host (where, move, close, open,
 * home), the sensor's is a frame sent (streaming) or a poll answered (polled); both numbered
 * from 1. Trigger: `at=N` hits units N … N+count−1, `after=N` is `at=N+1`, `every=N` hits
 * count units from every N-th; no trigger means "the next unit" (for faults given on command).
 * What each kind does to a hit unit:
 * - drop: the unit's bytes are lost — a whole frame or answer, or its last `bytes=N` bytes
 *   (a short frame); a dropped move/close/open/home is never executed.
 * - garbage: `bytes=N` (default 16) junk bytes go out before the answer or frame; robot: the
 *   junk replaces the answer to `where`.
 * - corrupt: one bit of the frame or answer is flipped (robot: a digit of `where` becomes a letter).
 * - duplicate (sensor only): the frame or answer is sent twice.
 * - stall: the link falls silent for `ms=N` (required) before serving the unit.
 * - disconnect: the pseudo-terminal is closed (its symlink removed), as when a cable is
 *   pulled; with `ms=N` it comes back at the same symlink path after N ms.
 * Example: `drop:robot:after=20,count=5;garbage:sensor:every=100;stall:robot:at=30,ms=3000`.
 */
struct FaultSpec
{
    enum class Kind { Drop, Garbage, Corrupt, Duplicate, Stall, Disconnect };
    enum class Link { Robot, Sensor };
    enum class Trigger { Next, At, Every };

    Kind kind = Kind::Drop;
    Link link = Link::Robot;
    Trigger trigger = Trigger::Next;
    std::uint64_t unit = 0; ///< At: first unit hit; Every: the period
    std::uint64_t count = 1; ///< consecutive units hit
    int bytes = -1; ///< drop: bytes lost from the end (−1: all); garbage: junk bytes (−1: 16)
    int ms = -1; ///< stall: silence; disconnect: time until the port returns (−1: never)
    QString text; ///< as written

    /// @brief True when unit @p u (1-based) is hit. A Next trigger must be resolved to At first.
    bool hits(std::uint64_t u) const;

    /// @brief One FAULT of the grammar above; the error names the field at fault (kind, link, a
    /// parameter). Refuses duplicate on the robot, a stall without ms, and count ≥ every.
    static Expected<FaultSpec> parse(const QString &text);
    /// @brief Several faults separated by ';' (empty parts ignored).
    static Expected<std::vector<FaultSpec>> parseList(const QString &text);
    /// @brief The grammar's word for @p kind, e.g. "drop".
    static QString kindName(Kind kind);
    /// @brief "robot" or "sensor".
    static QString linkName(Link link);
};

} // namespace sc::core::device
