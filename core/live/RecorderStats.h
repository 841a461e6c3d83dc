#pragma once

#include <QString>

#include <cstdint>

namespace sc::core::live {

/// @brief What a recording has done so far.
struct RecorderStats
{
    QString path;
    bool recording = false;
    std::uint64_t samples = 0; ///< rows written
    /// Samples the buffer overwrote before the recorder could read them (the ring was overrun);
    /// they are missing from the file, and the trailer says so.
    std::uint64_t overrunSamples = 0;
    std::uint64_t overrunEvents = 0; ///< reads that found a gap
    /// Gaps in the link's sequence numbers seen in the recorded stream (lost before the buffer).
    std::uint64_t sequenceGaps = 0;
    qint64 bytesWritten = 0;
    double firstTimeS = 0.0;
    double lastTimeS = 0.0;
    double durationS() const { return samples > 1 ? lastTimeS - firstTimeS : 0.0; }
    QString error; ///< empty unless a write failed (the recording then stopped)
};

} // namespace sc::core::live
