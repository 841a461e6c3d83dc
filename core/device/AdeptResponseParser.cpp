#include "core/device/AdeptResponseParser.h"

namespace sc::core::device {

void AdeptResponseParser::reset()
{
    m_status = Status::NeedMore;
    m_fields = {};
    m_fieldCount = 0;
    m_line.clear();
    m_sawCr = false;
    m_error = {};
}

AdeptResponseParser::Status AdeptResponseParser::fail(QString message)
{
    m_status = Status::Failed;
    m_error = calibration::makeError(std::move(message), {}, 0, AdeptProtocol::fieldName(m_fieldCount));
    return m_status;
}

AdeptResponseParser::Status AdeptResponseParser::feed(QByteArrayView bytes)
{
    for (qsizetype i = 0; i < bytes.size() && m_status != Status::Failed; ++i) {
        const char c = bytes[i];
        if (m_status == Status::Complete)
            return fail(QStringLiteral("unexpected bytes after the %1th field: '%2' (wrong field count?)")
                            .arg(AdeptProtocol::kFieldCount)
                            .arg(AdeptProtocol::escape(bytes.sliced(i))));
        if (m_sawCr) {
            if (c != '\n')
                return fail(QStringLiteral("CR not followed by LF in line %1 (got %2)")
                                .arg(m_fieldCount + 1)
                                .arg(AdeptProtocol::describeByte(static_cast<std::uint8_t>(c))));
            m_sawCr = false;
            auto value = AdeptProtocol::parseNumberLine(m_line, m_fieldCount);
            if (!value)
                return fail(value.error().message);
            m_fields[static_cast<std::size_t>(m_fieldCount)] = *value;
            ++m_fieldCount;
            m_line.clear();
            if (m_fieldCount == AdeptProtocol::kFieldCount)
                m_status = Status::Complete;
            continue;
        }
        if (c == '\r') {
            m_sawCr = true;
            continue;
        }
        if (c == '\n')
            return fail(QStringLiteral("LF without CR in line %1").arg(m_fieldCount + 1));
        if (!AdeptProtocol::isNumberByte(c))
            return fail(QStringLiteral("byte %1 cannot be part of a number (line %2 so far: '%3')")
                            .arg(AdeptProtocol::describeByte(static_cast<std::uint8_t>(c)))
                            .arg(m_fieldCount + 1)
                            .arg(AdeptProtocol::escape(m_line)));
        m_line += c;
        if (m_line.size() > AdeptProtocol::kMaxLineLength)
            return fail(QStringLiteral("line %1 is longer than %2 bytes without CR LF")
                            .arg(m_fieldCount + 1)
                            .arg(AdeptProtocol::kMaxLineLength));
    }
    return m_status;
}

} // namespace sc::core::device
