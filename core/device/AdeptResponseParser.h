#pragma once

#include "core/device/AdeptProtocol.h"

#include <QByteArray>

#include <array>

namespace sc::core::device {

/**
 * @brief Incremental parser of the controller's answer to `where`: four ASCII numbers, each
 * ended by CR LF (App. G `Get_Str`). Feed it bytes as they arrive; it says when the answer is
 * complete, or why it is garbage — as soon as the garbage is visible, so that the link fails
 * fast instead of waiting for its timeout.
 *
 * Garbage is: a byte that cannot be part of a number, a CR not followed by LF, an LF without
 * CR, a line longer than AdeptProtocol::kMaxLineLength, a line with several fields, an empty
 * line, a non-number, and bytes after the fourth field (a wrong field count).
 */
class AdeptResponseParser
{
public:
    enum class Status { NeedMore, Complete, Failed };

    /// @brief Forget everything; ready for the next answer.
    void reset();
    /// @brief Consumes @p bytes; returns the status after them.
    Status feed(QByteArrayView bytes);
    /// @brief The status after the last feed(); NeedMore after reset().
    Status status() const { return m_status; }
    /// @brief The fields in controller units (mm, mm, mm, deg); valid once Complete.
    const std::array<double, AdeptProtocol::kFieldCount> &fields() const { return m_fields; }
    /// @brief The reason; valid once Failed.
    const Error &error() const { return m_error; }
    /// @brief Number of fields parsed so far.
    int fieldsDone() const { return m_fieldCount; }
    /// @brief Bytes of the current, unfinished line (for "incomplete answer" messages).
    const QByteArray &partialLine() const { return m_line; }

private:
    Status fail(QString message);

    Status m_status = Status::NeedMore;
    std::array<double, AdeptProtocol::kFieldCount> m_fields {};
    int m_fieldCount = 0;
    QByteArray m_line;
    bool m_sawCr = false;
    Error m_error;
};

} // namespace sc::core::device
