#include "core/device/CancelToken.h"

#include <chrono>

namespace sc::core::device {

void CancelToken::cancel()
{
    {
        std::lock_guard lock(m_mutex);
        m_cancelled.store(true, std::memory_order_release);
    }
    m_wake.notify_all();
}

void CancelToken::clear()
{
    std::lock_guard lock(m_mutex);
    m_cancelled.store(false, std::memory_order_release);
}

bool CancelToken::waitFor(int ms) const
{
    std::unique_lock lock(m_mutex);
    return m_wake.wait_for(lock, std::chrono::milliseconds(ms), [this] { return isCancelled(); });
}

} // namespace sc::core::device
