#include "core/device/AdeptCommandParser.h"

namespace sc::core::device {

void AdeptCommandParser::reset()
{
    m_inMove = false;
    m_move = {};
    m_field = 0;
    m_line.clear();
    m_sawCr = false;
    m_bad.reset();
}

std::vector<AdeptCommandParser::Event> AdeptCommandParser::feed(QByteArrayView bytes)
{
    std::vector<Event> events;
    auto spoil = [&](QString message) {
        if (!m_bad)
            m_bad = calibration::makeError(QStringLiteral("move: %1 (move ignored)").arg(message), {}, 0,
                                           AdeptProtocol::fieldName(m_field));
    };
    auto endLine = [&] {
        if (!m_bad) {
            auto value = AdeptProtocol::parseNumberLine(m_line, m_field);
            if (value)
                m_move.fields[static_cast<std::size_t>(m_field)] = *value;
            else
                spoil(value.error().message);
        }
        m_line.clear();
        if (++m_field == AdeptProtocol::kFieldCount) {
            if (m_bad)
                events.push_back({std::nullopt, m_bad});
            else
                events.push_back({m_move, std::nullopt});
            reset();
        }
    };
    for (const char c : bytes) {
        if (!m_inMove) {
            const auto command = AdeptProtocol::commandFromByte(static_cast<std::uint8_t>(c));
            if (!command) {
                events.push_back({std::nullopt,
                                  calibration::makeError(
                                      QStringLiteral("invalid command byte %1")
                                          .arg(AdeptProtocol::describeByte(static_cast<std::uint8_t>(c))))});
                continue;
            }
            if (*command == AdeptCommand::Move) {
                m_inMove = true;
                m_move = {AdeptCommand::Move, {}};
                continue;
            }
            events.push_back({AdeptRequest {*command, {}}, std::nullopt});
            continue;
        }
        if (m_sawCr) {
            m_sawCr = false;
            if (c != '\n')
                spoil(QStringLiteral("CR not followed by LF"));
            endLine();
            continue;
        }
        if (c == '\r') {
            m_sawCr = true;
            continue;
        }
        if (c == '\n') {
            spoil(QStringLiteral("LF without CR"));
            endLine();
            continue;
        }
        if (!AdeptProtocol::isNumberByte(c))
            spoil(QStringLiteral("byte %1 cannot be part of a number")
                      .arg(AdeptProtocol::describeByte(static_cast<std::uint8_t>(c))));
        if (m_line.size() < AdeptProtocol::kMaxLineLength)
            m_line += c;
        else
            spoil(QStringLiteral("line longer than %1 bytes").arg(AdeptProtocol::kMaxLineLength));
    }
    return events;
}

} // namespace sc::core::device
