// Device benchmarks (issue 6 targets):
//   BM_StreamOverPty/1000/60  1 kHz six-channel streaming over a pseudo-terminal for 60 s,
//                             emulator backed by the simulated cell → SerialSensorLink; counts
//                             lost, duplicated and corrupt frames (target: zero lost).
//   BM_StreamOverPty/7000/10  the same at 7 kHz (high-end Ethernet F/T sensor rate) for 10 s.
//   BM_DecoderThroughput      the streaming decoder alone on a synthetic 7 kHz stream (one
//                             second of frames per iteration, in pty-sized pieces).
// Run: build-release/tests/bench/bench_device [--benchmark_filter=...]
// SPLINECELL_BENCH_STREAM_S overrides the streaming duration (seconds).
#include "core/device/DaqProtocol.h"
#include "core/device/DaqStreamDecoder.h"
#include "core/device/Emulator.h"
#include "core/device/SerialSensorLink.h"
#include "core/sim/SimulatedCell.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QElapsedTimer>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <unistd.h>

using namespace sc::core;

namespace {

void BM_StreamOverPty(benchmark::State &state)
{
    const double rateHz = static_cast<double>(state.range(0));
    double seconds = static_cast<double>(state.range(1));
    if (const char *env = std::getenv("SPLINECELL_BENCH_STREAM_S"))
        seconds = std::atof(env);
    for (auto _ : state) {
        auto created = sim::SimulatedCell::create(sim::SimulatedCellConfig {});
        if (!created) {
            state.SkipWithError("simulated cell refused its default configuration");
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
        es.sensorLinkPath = dir.filePath(QStringLiteral("bench-sensor-%1").arg(::getpid()));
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
        // Start counting at the first frame read, so that bytes flushed at open do not count.
        auto first = link.readAvailable(1000);
        if (!first) {
            state.SkipWithError(first.error().toString().toStdString().c_str());
            return;
        }
        const auto base = link.stats();
        const auto emuBase = emulator.stats();
        QElapsedTimer timer;
        timer.start();
        std::uint64_t errors = 0;
        std::uint64_t batches = 0;
        while (timer.elapsed() < static_cast<qint64>(seconds * 1000.0)) {
            auto batch = link.readAvailable(100);
            if (!batch)
                ++errors;
            else
                ++batches;
        }
        const double elapsed = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
        const auto s = link.stats();
        const auto e = emulator.stats();
        emulator.stop();
        state.SetIterationTime(elapsed);
        state.counters["seconds"] = elapsed;
        state.counters["samples"] = static_cast<double>(s.samples - base.samples);
        state.counters["lost"] = static_cast<double>(s.lost - base.lost);
        state.counters["duplicated"] = static_cast<double>(s.duplicated - base.duplicated);
        state.counters["corrupt"] = static_cast<double>(s.corrupt - base.corrupt);
        state.counters["received_hz"] = static_cast<double>(s.samples - base.samples) / elapsed;
        state.counters["emulator_hz"] = e.achievedRateHz;
        state.counters["emulator_unsent_bytes"] = static_cast<double>(e.unsentBytes - emuBase.unsentBytes);
        state.counters["emulator_slips"] = static_cast<double>(e.scheduleSlips);
        state.counters["read_errors"] = static_cast<double>(errors);
        state.counters["batches"] = static_cast<double>(batches);
    }
}
BENCHMARK(BM_StreamOverPty)
    ->Args({1000, 60})
    ->Args({7000, 10})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

void BM_DecoderThroughput(benchmark::State &state)
{
    constexpr int kFrames = 7000; // one second at 7 kHz
    QByteArray stream;
    stream.reserve(kFrames * device::DaqProtocol::kFrameSize);
    for (int i = 0; i < kFrames; ++i) {
        device::DaqProtocol::Counts c {};
        for (int k = 0; k < 6; ++k)
            c[static_cast<std::size_t>(k)] = static_cast<std::int16_t>((i * 37 + k * 1000) % 65536 - 32768);
        stream += device::DaqProtocol::encodeFrame(static_cast<std::uint16_t>(i), c);
    }
    // The pty hands the reader pieces of a few frames; 61 bytes is deliberately not a multiple of 18.
    constexpr qsizetype kPiece = 61;
    device::DaqStreamDecoder decoder;
    std::vector<cell::RawSample> out;
    out.reserve(kFrames + 16);
    std::uint64_t samples = 0;
    for (auto _ : state) {
        decoder.resynchronise();
        out.clear();
        for (qsizetype i = 0; i < stream.size(); i += kPiece)
            decoder.feed(stream.constData() + i, std::min(kPiece, stream.size() - i), out, 0);
        samples += out.size();
        benchmark::DoNotOptimize(out.data());
    }
    const auto s = decoder.stats();
    state.SetItemsProcessed(static_cast<std::int64_t>(samples));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * stream.size());
    state.counters["lost"] = static_cast<double>(s.lost);
    state.counters["duplicated"] = static_cast<double>(s.duplicated);
    state.counters["corrupt"] = static_cast<double>(s.corrupt);
    state.counters["realtime_factor_at_7kHz"]
        = benchmark::Counter(static_cast<double>(samples) / 7000.0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecoderThroughput);

} // namespace

int main(int argc, char **argv)
{
    // QSerialPort wants an application object (its notifiers need an event dispatcher).
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
