// Live-force benchmarks (issue 6 targets):
//   BM_Recorder7kHz/10        a 7 kHz synthetic stream (high-end Ethernet F/T sensors) pushed
//                             into a WrenchBuffer in real time while a CsvRecorder drains it to
//                             a file; target: zero lost (overrun) samples.
//   BM_RecorderThroughput     the recorder's ceiling: samples/s written with zero loss when the
//                             producer only waits for the recorder to keep within half the ring.
//   BM_PtyStreamToBuffer/1000/10
//                             1 kHz six-channel streaming over a pseudo-terminal: Emulator (stream
//                             mode, backed by the simulated cell) → SerialSensorLink → the
//                             version-2 sensor chain → WrenchBuffer, recorded by a CsvRecorder;
//                             target: zero lost, duplicated and corrupt frames (SensorLinkStats),
//                             no buffer overrun.
// Run: build/tests/bench/bench_live [--benchmark_filter=...]
// SPLINECELL_BENCH_LIVE_S overrides the duration of the timed runs in seconds (the report
// uses 60: SPLINECELL_BENCH_LIVE_S=60 bench_live --benchmark_filter=PtyStream).
#include "core/device/Emulator.h"
#include "core/device/SerialSensorLink.h"
#include "core/live/CsvRecorder.h"
#include "core/live/WrenchBuffer.h"
#include "core/sim/SimulatedCell.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"
#include "core/sim/ThesisSensor.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <unistd.h>

using namespace sc::core;

namespace {

double durationS(double fallback)
{
    if (const char *env = std::getenv("SPLINECELL_BENCH_LIVE_S"))
        return std::atof(env);
    return fallback;
}

live::WrenchSample synthetic(std::uint32_t i, double rateHz)
{
    live::WrenchSample s;
    s.sequence = i;
    s.timeS = i / rateHz;
    for (std::size_t e = 0; e < 6; ++e)
        s.counts[e] = static_cast<std::int16_t>((i * 37u + e * 1000u) % 4096u) - 2048;
    for (std::size_t a = 0; a < 6; ++a)
        s.wrench.v[a] = 0.001 * static_cast<double>(s.counts[a]) * (a < 3 ? 10.0 : 0.5);
    return s;
}

void BM_Recorder7kHz(benchmark::State &state)
{
    const double rateHz = 7000.0;
    const double seconds = durationS(static_cast<double>(state.range(0)));
    for (auto _ : state) {
        QTemporaryDir dir;
        auto buffer = std::make_shared<live::WrenchBuffer>(); // 65536: 9.4 s at 7 kHz
        live::CsvRecorder recorder(buffer);
        if (auto ok = recorder.start(dir.filePath(QStringLiteral("bench-7k.csv"))); !ok) {
            state.SkipWithError(ok.error().toString().toStdString().c_str());
            return;
        }
        // Real time: 7 samples per millisecond against an absolute schedule.
        const auto total = static_cast<std::uint32_t>(seconds * rateHz);
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<live::WrenchSample> batch;
        std::uint32_t pushed = 0;
        for (std::uint32_t ms = 1; pushed < total; ++ms) {
            std::this_thread::sleep_until(t0 + std::chrono::milliseconds(ms));
            const auto due = std::min<std::uint32_t>(total, static_cast<std::uint32_t>(ms * rateHz / 1000.0));
            batch.clear();
            for (; pushed < due; ++pushed)
                batch.push_back(synthetic(pushed, rateHz));
            buffer->push(batch);
        }
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        auto stats = recorder.stop();
        if (!stats) {
            state.SkipWithError(stats.error().toString().toStdString().c_str());
            return;
        }
        state.SetIterationTime(elapsed);
        state.counters["pushed"] = pushed;
        state.counters["recorded"] = static_cast<double>(stats->samples);
        state.counters["lost"] = static_cast<double>(stats->overrunSamples + (pushed - stats->samples));
        state.counters["pushed_per_s"] = pushed / elapsed;
        state.counters["file_MB"] = static_cast<double>(stats->bytesWritten) / 1e6;
        state.counters["ring_wrapped_not_lost"] = static_cast<double>(buffer->overwritten());
    }
}
BENCHMARK(BM_Recorder7kHz)->Arg(10)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

void BM_RecorderThroughput(benchmark::State &state)
{
    constexpr std::uint32_t kSamples = 500000;
    for (auto _ : state) {
        QTemporaryDir dir;
        auto buffer = std::make_shared<live::WrenchBuffer>();
        live::CsvRecorder recorder(buffer, {5, false});
        if (auto ok = recorder.start(dir.filePath(QStringLiteral("bench-max.csv"))); !ok) {
            state.SkipWithError(ok.error().toString().toStdString().c_str());
            return;
        }
        QElapsedTimer timer;
        timer.start();
        std::vector<live::WrenchSample> batch;
        for (std::uint32_t i = 0; i < kSamples;) {
            while (buffer->totalPushed() - recorder.stats().samples > buffer->capacity() / 2)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            batch.clear();
            for (int k = 0; k < 1000 && i < kSamples; ++k, ++i)
                batch.push_back(synthetic(i, 7000.0));
            buffer->push(batch);
        }
        auto stats = recorder.stop();
        const double elapsed = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
        if (!stats) {
            state.SkipWithError(stats.error().toString().toStdString().c_str());
            return;
        }
        state.SetIterationTime(elapsed);
        state.counters["samples_per_s"] = static_cast<double>(stats->samples) / elapsed;
        state.counters["MB_per_s"] = static_cast<double>(stats->bytesWritten) / 1e6 / elapsed;
        state.counters["lost"] = static_cast<double>(stats->overrunSamples + (kSamples - stats->samples));
        state.counters["bytes_per_row"]
            = static_cast<double>(stats->bytesWritten) / static_cast<double>(kSamples);
    }
}
BENCHMARK(BM_RecorderThroughput)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_PtyStreamToBuffer(benchmark::State &state)
{
    const double rateHz = static_cast<double>(state.range(0));
    const double seconds = durationS(static_cast<double>(state.range(1)));
    for (auto _ : state) {
        auto created = sim::SimulatedCell::create(sim::SimulatedCellConfig {});
        auto chain = sim::ThesisSensor::chain();
        if (!created || !chain) {
            state.SkipWithError("simulated cell or sensor chain refused the defaults");
            return;
        }
        std::shared_ptr<sim::SimulatedCell> cell = std::move(*created);
        cell->loadPart(0);
        sim::SimulatedRobotLink robot(cell);
        sim::SimulatedSensorLink sensor(cell);
        QTemporaryDir dir;
        device::EmulatorSettings es;
        es.mode = device::SensorMode::Streaming;
        es.rateHz = rateHz;
        es.sensorLinkPath = dir.filePath(QStringLiteral("bench-live-sensor-%1").arg(::getpid()));
        device::Emulator emulator(robot, sensor, es);
        if (auto ok = emulator.start(); !ok) {
            state.SkipWithError(ok.error().toString().toStdString().c_str());
            return;
        }
        device::SerialSensorSettings ss;
        ss.serial.portName = emulator.sensorPort();
        ss.serial.baudRate = 921600;
        ss.mode = device::SensorMode::Streaming;
        device::SerialSensorLink link(ss);
        if (auto ok = link.open(); !ok) {
            state.SkipWithError(ok.error().toString().toStdString().c_str());
            return;
        }
        if (auto first = link.readAvailable(1000); !first) { // bytes flushed at open do not count
            state.SkipWithError(first.error().toString().toStdString().c_str());
            return;
        }
        auto buffer = std::make_shared<live::WrenchBuffer>();
        live::CsvRecorder recorder(buffer);
        if (auto ok = recorder.start(dir.filePath(QStringLiteral("bench-pty.csv"))); !ok) {
            state.SkipWithError(ok.error().toString().toStdString().c_str());
            return;
        }
        const auto base = link.stats();
        QElapsedTimer timer;
        timer.start();
        std::uint64_t errors = 0;
        std::int64_t t0Ns = -1;
        std::vector<live::WrenchSample> batch;
        while (timer.elapsed() < static_cast<qint64>(seconds * 1000.0)) {
            auto got = link.readAvailable(100);
            if (!got) {
                ++errors;
                continue;
            }
            batch.clear();
            for (const cell::RawSample &r : *got) {
                if (t0Ns < 0)
                    t0Ns = r.hostTimeNs;
                live::WrenchSample s;
                s.timeS = static_cast<double>(r.hostTimeNs - t0Ns) * 1e-9;
                s.sequence = r.sequence;
                s.counts = r.counts;
                s.wrench = chain->wrenchFromCounts(r.counts);
                batch.push_back(s);
            }
            buffer->push(batch);
        }
        const double elapsed = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
        const auto s = link.stats();
        emulator.stop();
        auto rec = recorder.stop();
        state.SetIterationTime(elapsed);
        state.counters["seconds"] = elapsed;
        state.counters["samples"] = static_cast<double>(s.samples - base.samples);
        state.counters["received_hz"] = static_cast<double>(s.samples - base.samples) / elapsed;
        state.counters["lost"] = static_cast<double>(s.lost - base.lost);
        state.counters["duplicated"] = static_cast<double>(s.duplicated - base.duplicated);
        state.counters["corrupt"] = static_cast<double>(s.corrupt - base.corrupt);
        state.counters["read_errors"] = static_cast<double>(errors);
        state.counters["link_queue_overflow"] = static_cast<double>(link.queueOverflows());
        state.counters["buffered"] = static_cast<double>(buffer->totalPushed());
        state.counters["recorded"] = rec ? static_cast<double>(rec->samples) : -1.0;
        state.counters["recorder_overrun"] = rec ? static_cast<double>(rec->overrunSamples) : -1.0;
    }
}
BENCHMARK(BM_PtyStreamToBuffer)->Args({1000, 10})->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv); // QSerialPort's notifiers need an application object
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
