#include "core/live/WrenchBuffer.h"

#include <algorithm>

namespace sc::core::live {

WrenchBuffer::WrenchBuffer(std::size_t capacity)
    : m_ring(std::max<std::size_t>(capacity, 1))
{ }

void WrenchBuffer::push(std::span<const WrenchSample> samples)
{
    const std::lock_guard lock(m_mutex);
    const std::size_t cap = m_ring.size();
    for (const WrenchSample &s : samples) {
        m_ring[static_cast<std::size_t>(m_next % cap)] = s;
        ++m_next;
    }
    if (m_next - m_first > cap) {
        m_overwritten += m_next - cap - m_first;
        m_first = m_next - cap;
    }
}

std::vector<WrenchSample> WrenchBuffer::window(double windowS) const
{
    const std::lock_guard lock(m_mutex);
    std::vector<WrenchSample> out;
    if (m_next == m_first)
        return out;
    const std::size_t cap = m_ring.size();
    const double newest = m_ring[static_cast<std::size_t>((m_next - 1) % cap)].timeS;
    std::uint64_t begin = m_next;
    while (begin > m_first && newest - m_ring[static_cast<std::size_t>((begin - 1) % cap)].timeS <= windowS)
        --begin;
    out.reserve(static_cast<std::size_t>(m_next - begin));
    for (std::uint64_t i = begin; i < m_next; ++i)
        out.push_back(m_ring[static_cast<std::size_t>(i % cap)]);
    return out;
}

std::vector<WrenchSample> WrenchBuffer::readFrom(std::uint64_t fromIndex, std::uint64_t &nextIndex,
                                                 std::uint64_t *missed) const
{
    const std::lock_guard lock(m_mutex);
    const std::uint64_t begin = std::clamp(fromIndex, m_first, m_next);
    if (missed)
        *missed = begin > fromIndex ? begin - fromIndex : 0;
    std::vector<WrenchSample> out;
    out.reserve(static_cast<std::size_t>(m_next - begin));
    const std::size_t cap = m_ring.size();
    for (std::uint64_t i = begin; i < m_next; ++i)
        out.push_back(m_ring[static_cast<std::size_t>(i % cap)]);
    nextIndex = m_next;
    return out;
}

std::uint64_t WrenchBuffer::totalPushed() const
{
    const std::lock_guard lock(m_mutex);
    return m_next;
}

std::uint64_t WrenchBuffer::overwritten() const
{
    const std::lock_guard lock(m_mutex);
    return m_overwritten;
}

std::size_t WrenchBuffer::size() const
{
    const std::lock_guard lock(m_mutex);
    return static_cast<std::size_t>(m_next - m_first);
}

void WrenchBuffer::clear()
{
    const std::lock_guard lock(m_mutex);
    m_first = m_next;
}

} // namespace sc::core::live
