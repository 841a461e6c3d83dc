#include "core/device/DaqStreamDecoder.h"

#include "core/device/Crc16.h"
#include "core/device/DaqProtocol.h"

#include <cstring>

namespace sc::core::device {

namespace {

std::uint16_t getU16(const char *p)
{
    const auto *b = reinterpret_cast<const std::uint8_t *>(p);
    return static_cast<std::uint16_t>((b[0] << 8) | b[1]);
}

} // namespace

DaqStreamDecoder::DaqStreamDecoder()
{
    m_buffer.reserve(4096);
}

void DaqStreamDecoder::reset()
{
    resynchronise();
    m_stats = {};
    m_discarded = 0;
    m_sequenceResets = 0;
}

void DaqStreamDecoder::resynchronise()
{
    m_buffer.clear();
    m_start = 0;
    m_haveLast = false;
}

void DaqStreamDecoder::accept(const char *frame, std::vector<cell::RawSample> &out, std::int64_t hostTimeNs)
{
    const std::uint16_t sequence = getU16(frame + 2);
    if (m_haveLast) {
        const auto step = static_cast<std::uint16_t>(sequence - m_lastSequence);
        const auto behind = static_cast<std::uint16_t>(m_lastSequence - sequence);
        if (step == 0 || (step >= 0x8000 && behind <= kDuplicateWindow)) {
            ++m_stats.duplicated;
            return;
        }
        if (step >= 0x8000) {
            // Dropping these as old would lose up to 32768 good frames after a card reset. The
            // host's numbering goes on by one so that sequences stay increasing for the plots.
            ++m_sequenceResets;
            m_extended += 1;
        } else {
            m_stats.lost += step - 1u;
            m_extended += step;
        }
    } else {
        m_haveLast = true;
        m_extended = sequence;
    }
    m_lastSequence = sequence;
    ++m_stats.samples;
    cell::RawSample sample;
    sample.counts = DaqProtocol::readCounts(frame + 4);
    sample.sequence = m_extended;
    sample.hostTimeNs = hostTimeNs;
    out.push_back(sample);
}

void DaqStreamDecoder::feed(const char *data, qsizetype size, std::vector<cell::RawSample> &out,
                            std::int64_t hostTimeNs)
{
    m_buffer.append(data, size);
    const char *buf = m_buffer.constData();
    const qsizetype end = m_buffer.size();
    qsizetype pos = m_start;
    constexpr auto kSync0 = static_cast<char>(DaqProtocol::kSync0);
    constexpr auto kSync1 = static_cast<char>(DaqProtocol::kSync1);
    while (end - pos >= 2) {
        if (buf[pos] != kSync0 || buf[pos + 1] != kSync1) {
            // Skip to the next candidate sync byte in one go.
            const void *next = std::memchr(buf + pos + 1, kSync0, static_cast<std::size_t>(end - pos - 1));
            const qsizetype to = next ? static_cast<const char *>(next) - buf : end - 1;
            m_discarded += static_cast<std::uint64_t>(to - pos);
            pos = to;
            continue;
        }
        if (end - pos < DaqProtocol::kFrameSize)
            break;
        const char *frame = buf + pos;
        if (Crc16::compute(frame + 2, DaqProtocol::kCrcOffset - 2)
            != getU16(frame + DaqProtocol::kCrcOffset)) {
            ++m_stats.corrupt;
            m_discarded += 1;
            pos += 1;
            continue;
        }
        accept(frame, out, hostTimeNs);
        pos += DaqProtocol::kFrameSize;
    }
    // Compact now and then, not on every call: the buffer is small and memmove is cheap, but
    // a 7 kHz stream calls feed() thousands of times a second.
    if (pos == end) {
        m_buffer.clear();
        m_start = 0;
    } else if (pos > 4096) {
        m_buffer.remove(0, pos);
        m_start = 0;
    } else {
        m_start = pos;
    }
}

} // namespace sc::core::device
