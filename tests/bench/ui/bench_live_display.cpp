// The live force panel's display cost (issue 6 target: ≥ 30 frames/s while the GUI thread is
// busy ≤ 25 % of a core). A feeder thread pushes a paced 1 kHz (or 7 kHz) synthetic stream into
// the panel's WrenchBuffer; the panel's own 30 Hz timer pulls and draws, offscreen; the GUI
// thread's CPU time is read with clock_gettime(CLOCK_THREAD_CPUTIME_ID).
//   BM_LiveDisplay/<rate Hz>/<window s>/<seconds>/<signal>
// signal 0: the simulated cell's approach and contact (SimulatedApproachFeed) replayed in a
// loop — what the panel shows in use; signal 1: the worst case for painting, six sines of
// 0.5–5.5 Hz at full scale plus a 97 Hz ripple, so that every pixel column spans the plot.
// Run: build/tests/bench/bench_live_display -platform offscreen
// SPLINECELL_BENCH_LIVE_S overrides the duration in seconds; SPLINECELL_BENCH_LIVE_HIDDEN=1 leaves
// the panel hidden, so that the figure is the tick alone, without painting.
#include "core/live/SimulatedApproachFeed.h"
#include "core/live/WrenchBuffer.h"
#include "ui/AppContext.h"
#include "ui/LiveForcePanel.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <thread>

namespace {

double threadCpuSeconds()
{
    timespec ts {};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void BM_LiveDisplay(benchmark::State &state)
{
    const double rateHz = static_cast<double>(state.range(0));
    const int windowS = static_cast<int>(state.range(1));
    double seconds = static_cast<double>(state.range(2));
    if (const char *env = std::getenv("SPLINECELL_BENCH_LIVE_S"))
        seconds = std::atof(env);
    const bool worstCase = state.range(3) != 0;
    std::vector<sc::core::live::WrenchSample> replay;
    if (!worstCase) {
        sc::core::live::WrenchBuffer recorded(100000);
        if (auto ok = sc::core::live::SimulatedApproachFeed::fill(recorded); !ok) {
            state.SkipWithError(ok.error().toString().toStdString().c_str());
            return;
        }
        std::uint64_t next = 0;
        replay = recorded.readFrom(0, next);
    }
    for (auto _ : state) {
        auto buffer = std::make_shared<sc::core::live::WrenchBuffer>(1u << 19);
        sc::ui::LiveForcePanel panel(sc::ui::AppContext {});
        panel.setBuffer(buffer);
        panel.resize(1280, 800);
        if (!std::getenv("SPLINECELL_BENCH_LIVE_HIDDEN"))
            panel.show(); // hidden: the tick alone, without painting
        panel.setWindowSeconds(windowS);

        std::atomic<bool> stop {false};
        // A full window of history first, so that the plots draw a whole window from the start.
        const auto history = static_cast<std::uint32_t>(windowS * rateHz);
        std::thread feeder([&] {
            const auto t0 = std::chrono::steady_clock::now();
            std::vector<sc::core::live::WrenchSample> batch;
            std::uint32_t pushed = 0;
            for (std::uint32_t ms = 0; !stop.load(); ++ms) {
                std::this_thread::sleep_until(t0 + std::chrono::milliseconds(ms));
                const auto due = history + static_cast<std::uint32_t>(ms * rateHz / 1000.0);
                batch.clear();
                for (; pushed < due; ++pushed) {
                    sc::core::live::WrenchSample s;
                    if (!worstCase)
                        s = replay[pushed % replay.size()];
                    s.sequence = pushed;
                    s.timeS = pushed / rateHz;
                    if (worstCase) {
                        const double t = s.timeS;
                        for (std::size_t a = 0; a < 6; ++a)
                            s.wrench.v[a] = (a < 3 ? 10.0 : 0.2) * std::sin(2.0 * 3.14159265 * (0.5 + a) * t)
                                + 0.05 * std::sin(2.0 * 3.14159265 * 97.0 * t);
                        for (std::size_t e = 0; e < 6; ++e)
                            s.counts[e] = static_cast<std::int16_t>(400 + (pushed * 7 + e) % 31);
                    }
                    batch.push_back(s);
                }
                buffer->push(batch);
            }
        });

        // Let the window fill for a second before measuring.
        {
            QEventLoop warm;
            QTimer::singleShot(1000, &warm, &QEventLoop::quit);
            warm.exec();
        }
        const int ticks0 = panel.ticks();
        const std::uint64_t received0 = panel.samplesReceived();
        const double cpu0 = threadCpuSeconds();
        QElapsedTimer wall;
        wall.start();
        QEventLoop loop;
        QTimer::singleShot(static_cast<int>(seconds * 1000.0), &loop, &QEventLoop::quit);
        loop.exec();
        const double cpu = threadCpuSeconds() - cpu0;
        const double elapsed = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
        stop = true;
        feeder.join();

        state.SetIterationTime(elapsed);
        state.counters["fps"] = (panel.ticks() - ticks0) / elapsed;
        state.counters["gui_cpu_percent"] = 100.0 * cpu / elapsed;
        state.counters["gui_cpu_ms_per_s"] = 1000.0 * cpu / elapsed;
        state.counters["samples_per_s"] = static_cast<double>(panel.samplesReceived() - received0) / elapsed;
        state.counters["link_lost"] = static_cast<double>(panel.linkLost());
        state.counters["display_skipped"] = static_cast<double>(panel.displaySkipped());
    }
}
BENCHMARK(BM_LiveDisplay)
    ->Args({1000, 10, 10, 0})
    ->Args({1000, 60, 10, 0})
    ->Args({1000, 10, 10, 1})
    ->Args({1000, 60, 10, 1})
    ->Args({7000, 60, 10, 1})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

} // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv); // takes -platform offscreen
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
