#include "core/learning/InductionSearch.h"

#include <QTest>

#include <set>

using namespace sc::core::learning;

namespace {

State state(std::initializer_list<int> levels)
{
    State s;
    s.phase = TaskPhase::FineMotion;
    std::size_t i = 0;
    for (int l : levels)
        s.levels[i++] = static_cast<std::int8_t>(l);
    return s;
}

QStringList names(const std::vector<Move> &moves)
{
    QStringList out;
    for (const Move &m : moves)
        out << m.name();
    return out;
}

} // namespace

/// Learning by induction: the dominant component, the search tree's order, random start moves.
class TestInductionSearch : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void inducedMove_data()
    {
        QTest::addColumn<QList<int>>("levels");
        QTest::addColumn<int>("axis");
        QTest::addColumn<QString>("move");
        QTest::newRow("Fx+2 -> -X") << QList<int> {2, 0, 0, 0, 0, 0} << 0 << QStringLiteral("-X");
        QTest::newRow("Fx-2 -> +X") << QList<int> {-2, 0, 0, 0, 0, 0} << 0 << QStringLiteral("+X");
        QTest::newRow("Fy+3 -> -Y") << QList<int> {0, 3, 0, 0, 0, 0} << 1 << QStringLiteral("-Y");
        QTest::newRow("Fy-1 -> +Y") << QList<int> {0, -1, 0, 0, 0, 0} << 1 << QStringLiteral("+Y");
        QTest::newRow("Mx+2 -> +Y") << QList<int> {0, 0, 0, 2, 0, 0} << 3 << QStringLiteral("+Y");
        QTest::newRow("Mx-2 -> -Y") << QList<int> {0, 0, 0, -2, 0, 0} << 3 << QStringLiteral("-Y");
        QTest::newRow("My+2 -> -X") << QList<int> {0, 0, 0, 0, 2, 0} << 4 << QStringLiteral("-X");
        QTest::newRow("My-2 -> +X") << QList<int> {0, 0, 0, 0, -2, 0} << 4 << QStringLiteral("+X");
        QTest::newRow("Mz+1 -> -T") << QList<int> {0, 0, 0, 0, 0, 1} << 5 << QStringLiteral("-T");
        QTest::newRow("Mz-3 -> +T") << QList<int> {0, 0, 0, 0, 0, -3} << 5 << QStringLiteral("+T");
        // A strong torsion: a tooth flank well into its chamfer, the larger rotation first.
        QTest::newRow("Mz-4 -> +T×2") << QList<int> {0, 0, 0, 0, 0, -4} << 5 << QStringLiteral("+T×2");
        QTest::newRow("Mz+5 -> -T×2") << QList<int> {0, 0, 0, 0, 0, 5} << 5 << QStringLiteral("-T×2");
        QTest::newRow("Fz-2 (on the teeth) -> rotate +T")
            << QList<int> {0, 0, -2, 0, 0, 0} << 2 << QStringLiteral("+T");
        QTest::newRow("Fz+1 (tension) -> +Z") << QList<int> {0, 0, 1, 0, 0, 0} << 2 << QStringLiteral("+Z");
        QTest::newRow("weighted: Fz-5 beats Fx+1")
            << QList<int> {1, 0, -5, 0, 0, 0} << 2 << QStringLiteral("+T");
        QTest::newRow("weighted: Fy-3 beats Fx+2")
            << QList<int> {2, -3, 0, 0, 0, 0} << 1 << QStringLiteral("+Y");
        QTest::newRow("tie Fx/Fy goes to Fx") << QList<int> {2, -2, 0, 0, 0, 0} << 0 << QStringLiteral("-X");
        QTest::newRow("tie Mx/Fz goes to Mx") << QList<int> {0, 0, -2, 2, 0, 0} << 3 << QStringLiteral("+Y");
        QTest::newRow("quiet -> insert") << QList<int> {0, 0, 0, 0, 0, 0} << -1 << QStringLiteral("+Z");
    }
    void inducedMove()
    {
        QFETCH(QList<int>, levels);
        QFETCH(int, axis);
        QFETCH(QString, move);
        State s;
        s.phase = TaskPhase::FineMotion;
        for (int i = 0; i < kAxes; ++i)
            s.levels[static_cast<std::size_t>(i)] = static_cast<std::int8_t>(levels[i]);
        const TuningProfile p;
        QCOMPARE(InductionSearch::dominantComponent(s, LevelWeights(p)).axis, axis);
        QCOMPARE(InductionSearch(p).inducedMove(s).name(), move);
    }

    void treeOrder_data()
    {
        QTest::addColumn<QList<int>>("levels");
        QTest::addColumn<QStringList>("order");
        // Translate first (Fx dominant), corrective sign first, size 1 then 2; then rotate; then Y.
        QTest::newRow("Fx+3") << QList<int> {3, 0, 0, 0, 0, 0}
                              << QStringList {"-X", "-X×2", "+X", "+X×2", "+T", "+T×2",
                                              "-T", "-T×2", "+Y", "+Y×2", "-Y", "-Y×2"};
        // Rotate first (Fz compression calls for the rotation search, §5.6), clockwise (+T) first.
        QTest::newRow("Fz-3") << QList<int> {0, 0, -3, 0, 0, 0}
                              << QStringList {"+T", "+T×2", "-T", "-T×2", "+X", "+X×2",
                                              "-X", "-X×2", "+Y", "+Y×2", "-Y", "-Y×2"};
        // Mz dominant → rotate −T first; the translate branch follows the lateral evidence (Fy−1 → +Y).
        QTest::newRow("Mz+2 Fy-1") << QList<int> {0, -1, 0, 0, 0, 2}
                                   << QStringList {"-T", "-T×2", "+T", "+T×2", "+Y", "+Y×2",
                                                   "-Y", "-Y×2", "+X", "+X×2", "-X", "-X×2"};
        // Mz strong (level 4 or 5): both rotations larger size first; the translations as usual.
        QTest::newRow("Mz+4 Fy-1") << QList<int> {0, -1, 0, 0, 0, 4}
                                   << QStringList {"-T×2", "-T",   "+T×2", "+T",   "+Y", "+Y×2",
                                                   "-Y",   "-Y×2", "+X",   "+X×2", "-X", "-X×2"};
        // My dominant → −X; the rotation branch takes its sign from Mz (−1 → +T); Y last, from Mx (+1 → +Y).
        QTest::newRow("My+3 Mx+1 Mz-1")
            << QList<int> {0, 0, 0, 1, 3, -1} << QStringList {"-X", "-X×2", "+X", "+X×2", "+T", "+T×2",
                                                              "-T", "-T×2", "+Y", "+Y×2", "-Y", "-Y×2"};
        // Tension: insert first, then the usual branches.
        QTest::newRow("Fz+2") << QList<int> {0, 0, 2, 0, 0, 0}
                              << QStringList {"+Z",   "+Z×2", "+X",   "+X×2", "-X",   "-X×2", "+T",
                                              "+T×2", "-T",   "-T×2", "+Y",   "+Y×2", "-Y",   "-Y×2"};
        QTest::newRow("quiet") << QList<int> {0, 0, 0, 0, 0, 0} << QStringList {"+Z"};
    }
    void treeOrder()
    {
        QFETCH(QList<int>, levels);
        QFETCH(QStringList, order);
        State s;
        s.phase = TaskPhase::Insertion;
        for (int i = 0; i < kAxes; ++i)
            s.levels[static_cast<std::size_t>(i)] = static_cast<std::int8_t>(levels[i]);
        const TuningProfile p;
        QCOMPARE(names(InductionSearch(p).searchTree(s)), order);
    }

    void sizesFromProfile()
    {
        TuningProfile p;
        p.searchSizes = {1};
        p.rotation.positiveFirst = false;
        // The rotation branch of a translate-first tree starts the other way round now.
        QCOMPARE(names(InductionSearch(p).searchTree(state({3, 0, 0, 0, 0, 0}))),
                 (QStringList {"-X", "+X", "-T", "+T", "+Y", "-Y"}));
        // Fz's own corrective move (+T) still decides a rotate-first tree.
        QCOMPARE(names(InductionSearch(p).searchTree(state({0, 0, -3, 0, 0, 0}))),
                 (QStringList {"+T", "-T", "+X", "-X", "+Y", "-Y"}));
    }

    void walkUntilSuccess()
    {
        const TuningProfile p;
        InductionSearch search(p);
        search.begin(state({3, 0, 0, 0, 0, 0}), false);
        QCOMPARE(search.current()->name(), QStringLiteral("-X"));
        search.report(false);
        QCOMPARE(search.current()->name(), QStringLiteral("-X×2"));
        search.report(false);
        QCOMPARE(search.current()->name(), QStringLiteral("+X"));
        search.report(true);
        QVERIFY(search.succeeded());
        QVERIFY(!search.current().has_value());
        QCOMPARE(search.tried(), std::size_t {3});
        search.report(false); // after success: ignored
        QVERIFY(search.succeeded());
    }

    void exhaustion()
    {
        const TuningProfile p;
        InductionSearch search(p);
        search.begin(state({0, 2, 0, 0, 0, 0}), false);
        std::size_t n = 0;
        while (search.current()) {
            search.report(false);
            ++n;
        }
        QCOMPARE(n, std::size_t {12});
        QVERIFY(search.exhausted());
        QVERIFY(!search.succeeded());
    }

    void randomStartFirstWhileEmpty()
    {
        const TuningProfile p;
        InductionSearch a(p, 7), b(p, 7);
        const State s = state({0, 0, -2, 0, 0, 0});
        a.begin(s, true);
        b.begin(s, true);
        QCOMPARE(a.candidates(), b.candidates()); // seeded: reproducible
        const Move first = a.candidates().front();
        QVERIFY(first.isTranslation() || first.isRotation());
        QVERIFY(first.steps >= 1 && first.steps <= 2);
        // The tree follows without repeating the random move.
        std::set<quint8> codes;
        for (const Move &m : a.candidates())
            QVERIFY(codes.insert(m.code()).second);
        QVERIFY(a.candidates().size() >= 12);
        // A quiet state gets no random move.
        a.begin(state({0, 0, 0, 0, 0, 0}), true);
        QCOMPARE(names(a.candidates()), QStringList {"+Z"});
    }

    void randomStartDistribution_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<bool>("twoStepsDrawn");
        // Gaussian, σ = one increment: the largest of three |draws| rounds to 2 in about a third of the
        // draws.
        QTest::newRow("gaussian") << int(StartMoveDistribution::Kind::Gaussian) << true;
        // Uniform over ±one increment: never past one increment.
        QTest::newRow("uniform") << int(StartMoveDistribution::Kind::Uniform) << false;
    }
    void randomStartDistribution()
    {
        QFETCH(int, kind);
        QFETCH(bool, twoStepsDrawn);
        TuningProfile p;
        p.startMoves.kind = static_cast<StartMoveDistribution::Kind>(kind);
        InductionSearch search(p, 42);
        std::set<MoveKind> kinds;
        int big = 0;
        const int n = 3000;
        for (int i = 0; i < n; ++i) {
            const Move m = search.randomStartMove();
            kinds.insert(m.kind);
            QVERIFY(m.steps == 1 || m.steps == 2);
            big += m.steps == 2 ? 1 : 0;
        }
        QCOMPARE(kinds.size(), std::size_t {6}); // ±X, ±Y, ±T all drawn
        if (twoStepsDrawn) {
            QVERIFY2(big > n / 5 && big < n / 2, qPrintable(QString::number(big)));
        } else {
            QCOMPARE(big, 0);
        }
    }

    void seedsDiffer()
    {
        const TuningProfile p;
        InductionSearch a(p, 1), b(p, 2);
        int same = 0;
        for (int i = 0; i < 50; ++i)
            same += a.randomStartMove() == b.randomStartMove() ? 1 : 0;
        QVERIFY(same < 50);
    }
};

QTEST_GUILESS_MAIN(TestInductionSearch)
#include "tst_inductionsearch.moc"
