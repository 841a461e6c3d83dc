#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace sc::core::device {

/**
 * @brief A cooperative cancel flag the owner of a link sets from any thread (stop, e-stop):
 * the link's bounded waits look at it every few milliseconds, and pacing waits wake at once,
 * so that a cancel never waits for a full timeout.
 *
 * The flag is sticky: it stays set until the owner clears it (after stopping, before the
 * retract move), so that a cancel raised between two link calls is not lost.
 */
class CancelToken
{
public:
    /// @brief Sets the flag and wakes every waitFor(); thread-safe.
    void cancel();
    /// @brief Clears the flag; thread-safe.
    void clear();
    /// @brief True from cancel() until clear(); any thread.
    bool isCancelled() const { return m_cancelled.load(std::memory_order_acquire); }
    /// @brief Waits up to @p ms milliseconds or until cancelled; returns true when cancelled
    /// (at once, without waiting, when the flag is set already). Const: a holder that may only
    /// observe the token (SafeRetract, the controller) may still pace on it.
    bool waitFor(int ms) const;

private:
    std::atomic<bool> m_cancelled {false};
    // The wait machinery is not the token's state: mutable so that waitFor() can be const.
    mutable std::mutex m_mutex;
    mutable std::condition_variable m_wake;
};

} // namespace sc::core::device
