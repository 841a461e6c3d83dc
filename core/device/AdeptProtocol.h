#pragma once

#include "calibration/Expected.h"
#include "core/cell/Pose.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <array>
#include <cstdint>
#include <optional>

namespace sc::core::device {

using calibration::Error;
using calibration::Expected;

/// The command bytes of the Adept controller program (App. G `ARUNrob.cpp`, test program of G1).
enum class AdeptCommand : std::uint8_t {
    Where = 0x01, ///< controller answers X, Y, Z, T, each an ASCII number ended by CR LF
    Move = 0x02, ///< followed by X, Y, Z, T, each an ASCII number ended by CR LF; no answer
    CloseGripper = 0x03, ///< no answer
    OpenGripper = 0x04, ///< no answer
    Home = 0x05, ///< no answer; the controller moves to its home pose
};

/**
 * @brief Encoder and field codec of the Adept controller protocol (App. G `ARUNrob.cpp`): pure,
 * no I/O. The controller speaks millimetres and degrees (X, Y, Z, T); SplineCell speaks metres
 * and radians, converted here and nowhere else.
 */
class AdeptProtocol
{
public:
    static constexpr int kFieldCount = 4; ///< X, Y, Z, T
    /// Longest accepted number line without CR LF: "%f" of ±99999 mm is 13 bytes; 32 leaves
    /// room for padding while catching a runaway stream of garbage quickly.
    static constexpr int kMaxLineLength = 32;
    /// Decimals the host sends: `sprintf("%f")` in `ARUNrob.cpp` Move() writes six.
    static constexpr int kMoveDecimals = 6;
    /// Decimals the emulated controller answers `where` with (0.1 µm, well below the 0.00036 in
    /// resolution of Table XII).
    static constexpr int kWhereDecimals = 4;

    /// @brief The command byte alone (where, close, open, home).
    static QByteArray encodeCommand(AdeptCommand command);
    /// @brief 0x02 followed by the four target fields in mm and degrees.
    static QByteArray encodeMove(const cell::Pose &target);
    /// @brief The controller's answer to `where`: four number lines in mm and degrees.
    static QByteArray encodeWhereAnswer(const cell::Pose &pose);
    /// @brief Four fields as number lines ("%.<decimals>f" CR LF each).
    static QByteArray encodeFields(const std::array<double, kFieldCount> &fields, int decimals);

    /// @brief SI pose → controller fields (mm, mm, mm, deg).
    static std::array<double, kFieldCount> toController(const cell::Pose &pose);
    /// @brief Controller fields (mm, mm, mm, deg) → SI pose.
    static cell::Pose fromController(const std::array<double, kFieldCount> &fields);

    /// @brief Parses one number line (without its CR LF); @p fieldIndex (0-based) names the
    /// field in the error. Rejects empty lines, several fields on one line, non-numbers, inf/nan.
    static Expected<double> parseNumberLine(QByteArrayView line, int fieldIndex);
    /// @brief True for the bytes that may appear in a number line (digits, sign, point, exponent, blank).
    static bool isNumberByte(char c);

    /// @brief The command a byte 0x01–0x05 stands for; nullopt for any other byte.
    static std::optional<AdeptCommand> commandFromByte(std::uint8_t byte);
    /// @brief "where", "move", "close gripper", "open gripper" or "home", for messages.
    static QString commandName(AdeptCommand command);
    /// @brief "X", "Y", "Z" or "T".
    static QString fieldName(int fieldIndex);
    /// @brief A byte for error messages: printable as 'c', others as 0xNN.
    static QString describeByte(std::uint8_t byte);
    /// @brief Bytes for error messages: printable ASCII as is, others as \xNN, cut at 40 bytes.
    static QString escape(QByteArrayView bytes);
};

} // namespace sc::core::device
