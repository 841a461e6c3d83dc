#include "core/learning/ExampleSequence.h"
#include "core/learning/ExperienceBase.h"
#include "core/learning/ExperienceCsv.h"

#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core::learning;

namespace {

/// A distinct state per location number n (its base-11 digits are the Fx, Fy, Fz, Mx levels), fine motion.
StateKey loc(int n)
{
    State s;
    s.phase = TaskPhase::FineMotion;
    for (std::size_t a = 0; a < 4; ++a, n /= 11)
        s.levels[a] = static_cast<std::int8_t>(n % 11 - 5);
    return s.key();
}

std::vector<SequenceStep> seq(const std::vector<int> &locations, const std::vector<double> &e, MoveKind kind)
{
    std::vector<SequenceStep> out;
    for (std::size_t i = 0; i < locations.size(); ++i)
        out.push_back({loc(locations[i]), Move(kind), e[i]});
    return out;
}

MoveRecord rec(int index, int before, MoveKind move, MoveOutcome outcome, int after, double eBefore)
{
    MoveRecord r;
    r.index = index;
    r.stateBefore = *State::fromKey(loc(before));
    r.state = *State::fromKey(loc(after));
    r.move = Move(move);
    r.outcome = outcome;
    r.eBefore = eBefore;
    return r;
}

} // namespace

/// Examples (§6.7.1): extraction, the lowest remaining total E, export and import.
class TestExperienceBase : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void emptyBase()
    {
        ExperienceBase b;
        QVERIFY(b.isEmpty());
        QVERIFY(!b.lookup(loc(1)).has_value());
        QCOMPARE(b.addSequence({}), 0u);
        QVERIFY(b.isEmpty());
    }

    void thesisExampleLowestRemainingE()
    {
        // §6.7.1: attempt 27 went L3-L5-L8-L9-L12-L16-L20, attempt 38 L2-L4-L7-L9-L11-L14-L18; attempt 43
        // reaches L9 and must follow the one whose remaining total E is lower.
        ExperienceBase b;
        const auto s27
            = b.addSequence(seq({3, 5, 8, 9, 12, 16, 20}, {5, 4, 3, 2.5, 2, 1, 0}, MoveKind::PlusX), 27);
        const auto s38
            = b.addSequence(seq({2, 4, 7, 9, 11, 14, 18}, {6, 5, 4, 2.5, 1.5, 0.5, 0}, MoveKind::MinusY), 38);
        QCOMPARE(b.sequenceCount(), std::size_t {2});
        QCOMPARE(b.stateCount(), std::size_t {13}); // L9 is shared
        QCOMPARE(b.stepCount(), std::size_t {14});
        const auto at9 = b.lookup(loc(9));
        QVERIFY(at9.has_value());
        QCOMPARE(at9->sequenceId, s38); // 2.5+1.5+0.5+0 = 4.5 < 2.5+2+1+0 = 5.5
        QCOMPARE(at9->position, 3u);
        QCOMPARE(at9->remainingE, 4.5);
        QCOMPARE(at9->remainingSteps, 4u);
        QCOMPARE(at9->move, Move(MoveKind::MinusY));
        // Locations only one sequence holds come from it.
        QCOMPARE(b.lookup(loc(12))->sequenceId, s27);
        QCOMPARE(b.lookup(loc(12))->remainingE, 3.0);
        QCOMPARE(b.lookup(loc(3))->remainingE, 17.5);
        QVERIFY(!b.lookup(loc(1)).has_value());
        // Following a sequence step by step.
        const auto next = b.stepOf(s38, 4);
        QVERIFY(next.has_value());
        QCOMPARE(next->remainingE, 2.0);
        QVERIFY(!b.stepOf(s38, 7).has_value());
        QVERIFY(!b.stepOf(99, 0).has_value());
    }

    void orderOfArrivalDoesNotMatter()
    {
        ExperienceBase b;
        b.addSequence(seq({2, 4, 7, 9, 11, 14, 18}, {6, 5, 4, 2.5, 1.5, 0.5, 0}, MoveKind::MinusY), 38);
        b.addSequence(seq({3, 5, 8, 9, 12, 16, 20}, {5, 4, 3, 2.5, 2, 1, 0}, MoveKind::PlusX), 27);
        QCOMPARE(b.lookup(loc(9))->move, Move(MoveKind::MinusY));
    }

    void ties_data()
    {
        QTest::addColumn<bool>("shorterSecond");
        QTest::addColumn<int>("winner"); // 1 or 2
        QTest::newRow("equal E: the shorter remainder wins") << true << 2;
        QTest::newRow("equal E and length: the older wins") << false << 1;
    }
    void ties()
    {
        QFETCH(bool, shorterSecond);
        QFETCH(int, winner);
        ExperienceBase b;
        const auto first = b.addSequence(seq({1, 2, 3}, {2, 1, 0}, MoveKind::PlusX));
        const auto second = shorterSecond ? b.addSequence(seq({50, 2}, {9, 1}, MoveKind::PlusY))
                                          : b.addSequence(seq({60, 2, 61}, {9, 1, 0}, MoveKind::PlusY));
        QCOMPARE(b.lookup(loc(2))->sequenceId, winner == 1 ? first : second);
    }

    void idsAndReset()
    {
        ExperienceBase b;
        QCOMPARE(b.addSequence(seq({1}, {1}, MoveKind::PlusX), 0, 7), 7u);
        QCOMPARE(b.addSequence(seq({2}, {1}, MoveKind::PlusX), 0, 7), 8u); // 7 is taken
        QCOMPARE(b.addSequence(seq({3}, {1}, MoveKind::PlusX)), 9u);
        QVERIFY(b.sequence(8) != nullptr);
        QVERIFY(b.sequence(5) == nullptr);
        b.reset();
        QVERIFY(b.isEmpty());
        QCOMPARE(b.stateCount(), std::size_t {0});
        QVERIFY(!b.lookup(loc(1)).has_value());
        QCOMPARE(b.addSequence(seq({1}, {1}, MoveKind::PlusX)), 1u);
    }

    void growsPastManyStates()
    {
        ExperienceBase b;
        std::vector<int> locs;
        std::vector<double> es;
        const int n = 5000; // past several doublings of the table (it starts at 1024 slots)
        for (int i = 0; i < 3 * n; ++i) {
            locs.push_back(i % n);
            es.push_back(1.0);
        }
        // One long sequence that visits every state three times: the last visit has the least left.
        b.addSequence(seq(locs, es, MoveKind::PlusTheta));
        QCOMPARE(b.stateCount(), std::size_t(n));
        for (int i = 0; i < n; ++i) {
            const auto c = b.lookup(loc(i));
            QVERIFY(c.has_value());
            QCOMPARE(c->position, static_cast<std::uint32_t>(2 * n + i));
        }
        QVERIFY(!b.lookup(loc(n)).has_value());
    }

    void extractThroughLowestE()
    {
        using K = MoveKind;
        using O = MoveOutcome;
        // 0 →(+X, failed)→ 1 →(−X back, E fell)→ 0 →(+T)→ 2 →(+Z)→ 3 →(+Z, crossed a threshold)→ 4 →(−Y)→ 5
        // →(+Z)→ 6
        const std::vector<MoveRecord> r {
            rec(0, 0, K::PlusX, O::Failed, 1, 3.0),        rec(1, 1, K::MinusX, O::Succeeded, 0, 4.0),
            rec(2, 0, K::PlusTheta, O::Succeeded, 2, 3.0), rec(3, 2, K::InsertZ, O::Progressed, 3, 1.0),
            rec(4, 3, K::InsertZ, O::Stalled, 4, 1.0),     rec(5, 4, K::MinusY, O::Succeeded, 5, 2.0),
            rec(6, 5, K::InsertZ, O::Progressed, 6, 0.0),
        };
        const auto steps = ExampleSequence::extract(r);
        const std::vector<SequenceStep> expected {{loc(0), Move(K::PlusTheta), 3.0},
                                                  {loc(2), Move(K::InsertZ), 1.0},
                                                  {loc(4), Move(K::MinusY), 2.0},
                                                  {loc(5), Move(K::InsertZ), 0.0}};
        QCOMPARE(steps, expected);
    }

    void extractLoopAtTheEnd()
    {
        using K = MoveKind;
        using O = MoveOutcome;
        // 7 → 8 → 9 → 8 → 10: the loop 8 → 9 → 8 is erased, the later move from 8 is kept.
        const std::vector<MoveRecord> r {
            rec(0, 7, K::PlusX, O::Succeeded, 8, 3), rec(1, 8, K::PlusY, O::Succeeded, 9, 2),
            rec(2, 9, K::MinusY, O::Succeeded, 8, 1), rec(3, 8, K::InsertZ, O::Progressed, 10, 2)};
        const auto steps = ExampleSequence::extract(r);
        QCOMPARE(steps.size(), std::size_t {2});
        QCOMPARE(steps[1].move, Move(K::InsertZ));
        QCOMPARE(steps[1].state, loc(8));
        QVERIFY(ExampleSequence::extract({}).empty());
    }

    void csvRoundTrip()
    {
        ExperienceBase b;
        b.addSequence(seq({3, 5, 8, 9}, {5, 4, 3, 2.5}, MoveKind::PlusX), 27);
        b.addSequence(seq({2, 9, 11}, {6, 2.5, 0.123456789012345}, MoveKind::MinusTheta), 38);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("exp.csv"));
        QVERIFY(ExperienceCsv::write(path, b.sequences()));
        auto read = ExperienceCsv::read(path);
        QVERIFY2(read, qPrintable(read ? QString() : read.error().toString()));
        QCOMPARE(read->size(), std::size_t {2});
        for (std::size_t i = 0; i < 2; ++i) {
            QCOMPARE((*read)[i].id, b.sequences()[i].id);
            QCOMPARE((*read)[i].assemblyId, b.sequences()[i].assemblyId);
            QCOMPARE((*read)[i].steps, b.sequences()[i].steps);
        }
    }

    void csvBadLines_data()
    {
        QTest::addColumn<QString>("content");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("message");
        const QString head = QStringLiteral(
            "# splinecell-experience 1\nsequence,assembly,step,phase,Fx,Fy,Fz,Mx,My,Mz,move,e\n");
        const QString good = QStringLiteral("1,0,0,fine-motion,0,0,-2,0,1,0,+X,2.0\n");
        QTest::newRow("not an export")
            << QStringLiteral("a,b\n") << 1 << QString() << QStringLiteral("not a SplineCell");
        QTest::newRow("bad header") << QStringLiteral("# splinecell-experience 1\nseq,x\n") << 2 << QString()
                                    << QStringLiteral("header");
        QTest::newRow("level 7") << head + QStringLiteral("1,0,0,fine-motion,0,0,7,0,0,0,+X,2\n") << 3
                                 << QStringLiteral("Fz") << QStringLiteral("level");
        QTest::newRow("bad phase") << head + QStringLiteral("1,0,0,search,0,0,0,0,0,0,+X,2\n") << 3
                                   << QStringLiteral("phase") << QStringLiteral("not a phase");
        QTest::newRow("bad move") << head + good + QStringLiteral("1,0,1,fine-motion,0,0,0,0,0,0,?X,2\n") << 4
                                  << QStringLiteral("move") << QStringLiteral("not a move");
        QTest::newRow("negative E") << head + QStringLiteral("1,0,0,insertion,0,0,0,0,0,0,+Z,-1\n") << 3
                                    << QStringLiteral("e") << QStringLiteral("E value");
        QTest::newRow("step out of order")
            << head + good + QStringLiteral("1,0,2,fine-motion,0,0,0,0,0,0,+X,1\n") << 4
            << QStringLiteral("step") << QStringLiteral("out of order");
        QTest::newRow("sequence resumed")
            << head + good + QStringLiteral("2,0,0,fine-motion,0,0,0,0,0,0,+X,1\n")
                + QStringLiteral("1,0,1,fine-motion,0,0,0,0,0,0,+X,1\n")
            << 5 << QStringLiteral("sequence") << QStringLiteral("continues");
        QTest::newRow("sequence 0") << head + QStringLiteral("0,0,0,fine-motion,0,0,0,0,0,0,+X,1\n") << 3
                                    << QStringLiteral("sequence") << QStringLiteral("sequence number");
        QTest::newRow("too few fields")
            << head + QStringLiteral("1,0,0\n") << 3 << QString() << QStringLiteral("fields");
        QTest::newRow("no header") << QStringLiteral("# splinecell-experience 1\n") << 1 << QString()
                                   << QStringLiteral("no header");
    }
    void csvBadLines()
    {
        QFETCH(QString, content);
        QFETCH(int, line);
        QFETCH(QString, field);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.csv"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(content.toUtf8());
        f.close();
        const auto read = ExperienceCsv::read(path);
        QVERIFY(!read);
        QCOMPARE(read.error().file, path);
        QCOMPARE(read.error().line, line);
        QCOMPARE(read.error().field, field);
        QVERIFY2(read.error().message.contains(message), qPrintable(read.error().toString()));
    }

    void csvMissingFile()
    {
        const auto read = ExperienceCsv::read(QStringLiteral("/nonexistent/exp.csv"));
        QVERIFY(!read);
        QVERIFY(read.error().message.contains(QStringLiteral("cannot be read")));
    }
};

QTEST_GUILESS_MAIN(TestExperienceBase)
#include "tst_experiencebase.moc"
