// The oracle count the cell session reports with every simulated assembly: the phase a push from
// the approach meshes depends on where the push stops, the profile's compressive Fz threshold, so
// a profile that changes it is counted with its own (OracleMoves::measureCapture).
#include "core/assembly/AssemblyResult.h"
#include "core/assembly/OracleMoves.h"
#include "core/session/CellSession.h"
#include "core/sim/SimulatedCell.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <vector>

using namespace sc::core;

namespace {

constexpr int kAssemblies = 40;
constexpr std::uint64_t kSeed = 1;

/// The count of parts 0…kAssemblies-1 of seed kSeed, with the capture measured at @p pushLimitN.
std::vector<int> expectedCounts(const sim::SimulatedCellConfig &config,
                                const learning::TuningProfile &profile)
{
    auto made = sim::SimulatedCell::create(config);
    if (!made)
        qFatal("%s", qPrintable(made.error().toString()));
    sim::SimulatedCell &cell = **made;
    const auto capture = assembly::OracleMoves::measureCapture(config, profile.fz.lower);
    std::vector<int> counts;
    for (int i = 0; i < kAssemblies; ++i) {
        cell.loadPart(static_cast<std::uint64_t>(i));
        counts.push_back(assembly::OracleMoves::count(cell, profile, capture).total());
    }
    return counts;
}

} // namespace

class TestSessionOracle : public QObject
{
    Q_OBJECT

private:
    /// Runs a batch on @p session and returns the oracle count of each assembly.
    std::vector<int> run(session::CellSession &session)
    {
        std::vector<int> counts(kAssemblies, -1);
        QSignalSpy finished(&session, &session::CellSession::batchFinished);
        const auto c = connect(&session, &session::CellSession::assemblyFinished, this,
                               [&counts](const assembly::AssemblyResult &r) {
                                   if (r.index >= 0 && r.index < kAssemblies)
                                       counts[static_cast<std::size_t>(r.index)] = r.oracleMoves;
                               });
        session::BatchRequest request;
        request.assemblies = kAssemblies;
        request.seed = kSeed;
        session.startBatch(request, access::Session::accessControlDisabled());
        [&] { QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000); }();
        disconnect(c);
        return counts;
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aProfileThatMovesTheThresholdIsCountedWithIt()
    {
        sim::SimulatedCellConfig config;
        config.errors.seed = kSeed;
        const learning::TuningProfile thesis;
        learning::TuningProfile gentle = thesis;
        gentle.name = QStringLiteral("gentle");
        gentle.fz.lower = -15.0; // a push stops earlier: the tooth chamfers turn the shaft less far
        const auto atThesis = expectedCounts(config, thesis);
        const auto atGentle = expectedCounts(config, gentle);
        int differ = 0;
        for (int i = 0; i < kAssemblies; ++i) {
            QVERIFY(atGentle[static_cast<std::size_t>(i)] >= atThesis[static_cast<std::size_t>(i)]);
            differ += atGentle[static_cast<std::size_t>(i)] != atThesis[static_cast<std::size_t>(i)] ? 1 : 0;
        }
        QVERIFY2(differ > 0, "no part of these between the two push angles: pick more parts");

        session::CellSession::Options options; // no database file: the worker keeps it in memory
        options.profile = thesis;
        options.simulation = config;
        session::CellSession session(options);
        QVERIFY(run(session) == atThesis);
        session.setProfile(gentle);
        QVERIFY(run(session) == atGentle);
        session.setProfile(thesis);
        QVERIFY(run(session) == atThesis);
    }
};

QTEST_GUILESS_MAIN(TestSessionOracle)
#include "tst_sessionoracle.moc"
