#pragma once

#include "calibration/Expected.h"
#include "core/cell/RobotLink.h"
#include "core/cell/SensorLink.h"
#include "core/device/EmulatorSettings.h"
#include "core/device/EmulatorStats.h"
#include "core/device/FaultSpec.h"

#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>

namespace sc::core::device {

using calibration::Expected;

/**
 * @brief Serves the Adept controller protocol and the sensor DAQ protocol on two
 * pseudo-terminals, backed by a cell::RobotLink and a cell::SensorLink (the simulated cell), so
 * that the whole serial path runs without hardware. Faults are injected on a schedule
 * (EmulatorSettings::faults) or on command (injectFault()).
 *
 * Each pseudo-terminal is served by its own QThread (poll() on the master, timed with ppoll()
 * against absolute deadlines, so a 1 kHz stream keeps its schedule); the backing links are
 * called under one mutex, so they need not be thread-safe, but must not be used by anyone
 * else while the emulator runs. The threads are plain loops, not event loops: a 1 kHz schedule
 * kept with nanosecond ppoll() is not one a QTimer keeps.
 *
 * Shutdown is bounded: every wait in the loops is a poll() of at most 20 ms that also watches
 * a wake-up eventfd, so a stop request is seen at once, and stop() waits for each thread at
 * most kStopWaitMs. The links, the logger and the next-part hook are called on the serving
 * threads and must return promptly (the simulated cell's do; a logger must not block on a
 * reader that does not read).
 */
class Emulator
{
public:
    Emulator(cell::RobotLink &robot, cell::SensorLink &sensor, EmulatorSettings settings);
    ~Emulator();
    Emulator(const Emulator &) = delete;
    Emulator &operator=(const Emulator &) = delete;

    /// @brief Checks the settings (rate, paths), naming the field at fault.
    static Expected<void> validate(const EmulatorSettings &settings);

    /// @brief Opens the backends, creates the pseudo-terminals (and symlinks), starts serving.
    Expected<void> start();
    /// The longest stop() expects to wait for a serving thread (the loops look at the stop
    /// flag every 20 ms at most; the rest is margin for a slow backend call or a loaded machine).
    static constexpr int kStopWaitMs = 2000;

    /// @brief Stops serving, closes the pseudo-terminals, removes the symlinks. Idempotent.
    /// Returns within kStopWaitMs unless a backend or the logger blocks (then it waits, and logs
    /// why, rather than leave a thread using freed links).
    void stop();
    /// @brief Between a successful start() and stop().
    bool isRunning() const { return m_running; }

    /// The path a client opens: the symlink if one was asked for, else the /dev/pts device.
    QString robotPort() const;
    QString sensorPort() const;
    /// The /dev/pts devices (change after a disconnect fault brings a port back).
    QString robotPty() const;
    QString sensorPty() const;

    /// @brief Adds a fault while running (any thread); a fault without trigger hits the next unit.
    void injectFault(const FaultSpec &spec);
    /// @brief Commands, polls, frames and faults served so far (any thread).
    EmulatorStats stats() const;
    /// @brief The settings it was made with (the symlink paths, mode, rate, faults).
    const EmulatorSettings &settings() const { return m_settings; }
    /// @brief Receives one line per notable event (faults fired, protocol errors), from the
    /// serving threads. Set before start().
    void setLogger(std::function<void(const QString &)> logger) { m_logger = std::move(logger); }
    /// @brief Called, under the lock of the backends, when the host closes the gripper after
    /// opening it: the assembled part was released and the next shaft taken, so the cell behind
    /// the emulator puts the next part in (as `learn` loads part i for assembly i). Set before
    /// start().
    void setNextPartHook(std::function<void()> hook) { m_nextPart = std::move(hook); }
    /// @brief Calls @p f under the lock the serving threads call the links under, and returns
    /// what it returns: the way for another thread (a test) to look at the cell behind the links
    /// while the emulator runs. @p f must return promptly, as the links must.
    template<typename F> decltype(auto) withBackends(F &&f)
    {
        const std::lock_guard lock(m_backendMutex);
        return std::forward<F>(f)();
    }

private:
    struct Channel;

    void runRobot();
    void runSensor();
    void log(const QString &line);

    cell::RobotLink &m_robot;
    cell::SensorLink &m_sensor;
    EmulatorSettings m_settings;
    std::function<void(const QString &)> m_logger;
    std::function<void()> m_nextPart;
    std::unique_ptr<Channel> m_robotChannel;
    std::unique_ptr<Channel> m_sensorChannel;
    std::mutex m_backendMutex;
    std::atomic<bool> m_stop {false};
    bool m_running = false;
    mutable std::mutex m_statsMutex;
    EmulatorStats m_stats;
};

} // namespace sc::core::device
