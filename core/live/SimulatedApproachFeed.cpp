#include "core/live/SimulatedApproachFeed.h"

#include "core/sim/SimulatedCell.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"
#include "core/sim/ThesisSensor.h"

#include <cmath>
#include <vector>

namespace sc::core::live {

using calibration::Expected;

Expected<int> SimulatedApproachFeed::fill(WrenchBuffer &buffer, const Options &options)
{
    sim::SimulatedCellConfig config;
    config.sensorNoise = options.noise;
    auto created = sim::SimulatedCell::create(config);
    if (!created)
        return created.error();
    std::shared_ptr<sim::SimulatedCell> cell = std::move(*created);
    auto chain = sim::ThesisSensor::chain(config.adc); // the forward chain the app applies
    if (!chain)
        return chain.error();
    sim::PartErrors errors;
    errors.dx = options.holeOffsetXM;
    errors.dy = options.holeOffsetYM;
    cell->setPartErrors(errors);
    sim::SimulatedRobotLink robot(cell);
    sim::SimulatedSensorLink sensor(cell);
    if (auto ok = robot.open(); !ok)
        return ok.error();
    if (auto ok = sensor.open(); !ok)
        return ok.error();

    const int perPose = options.samplesPerPose > 0
        ? options.samplesPerPose
        : std::max(1, static_cast<int>(std::lround(config.robot.secondsPerMove / config.sampleIntervalS)));
    const double x = config.robot.holeX;
    const double y = config.robot.holeY;
    calibration::Wrench bias;
    bool tared = false;
    int pushed = 0;
    std::vector<WrenchSample> batch(static_cast<std::size_t>(perPose));
    std::vector<cell::RawSample> raw(static_cast<std::size_t>(perPose));
    for (int step = 0; step <= options.steps; ++step) {
        const cell::Pose target {x, y, options.startHeightM - step * options.stepM, 0.0};
        if (auto moved = robot.moveTo(target); !moved)
            return moved.error();
        for (int i = 0; i < perPose; ++i) {
            auto r = sensor.read();
            if (!r)
                return r.error();
            raw[static_cast<std::size_t>(i)] = *r;
        }
        if (!tared) { // tare in free space, as the operator does before an assembly
            for (const auto &r : raw)
                bias = bias + chain->wrenchFromCounts(r.counts);
            for (double &v : bias.v)
                v /= perPose;
            tared = true;
        }
        for (int i = 0; i < perPose; ++i) {
            const cell::RawSample &r = raw[static_cast<std::size_t>(i)];
            WrenchSample &s = batch[static_cast<std::size_t>(i)];
            s.timeS = static_cast<double>(r.hostTimeNs) * 1e-9;
            s.sequence = r.sequence;
            s.counts = r.counts;
            s.wrench = chain->wrenchFromCounts(r.counts) - bias;
        }
        buffer.push(batch);
        pushed += perPose;
    }
    return pushed;
}

} // namespace sc::core::live
