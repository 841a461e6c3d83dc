#include "core/learning/Move.h"
#include "core/learning/State.h"
#include "core/learning/TuningProfile.h"

#include <QTest>

#include <set>

using namespace sc::core::learning;

/// The compact state key and the move codes and names.
class TestState : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void keyRoundTrip_data()
    {
        QTest::addColumn<QList<int>>("levels");
        QTest::addColumn<int>("phase");
        QTest::newRow("quiet approach") << QList<int> {0, 0, 0, 0, 0, 0} << 0;
        QTest::newRow("mixed fine motion") << QList<int> {1, -2, 3, -4, 5, -5} << 1;
        QTest::newRow("extremes insertion") << QList<int> {-5, -5, -5, 5, 5, 5} << 2;
    }
    void keyRoundTrip()
    {
        QFETCH(QList<int>, levels);
        QFETCH(int, phase);
        State s;
        s.phase = static_cast<TaskPhase>(phase);
        for (int i = 0; i < kAxes; ++i)
            s.levels[static_cast<std::size_t>(i)] = static_cast<std::int8_t>(levels[i]);
        const StateKey k = s.key();
        QVERIFY(k < (1u << 28));
        QVERIFY(k != kNoStateKey);
        const auto back = State::fromKey(k);
        QVERIFY(back.has_value());
        QCOMPARE(*back, s);
    }

    void keysAreUnique()
    {
        // Every level of every axis, one axis at a time, in every phase: no two share a key.
        std::set<StateKey> keys;
        int count = 0;
        for (int phase = 0; phase < kTaskPhaseCount; ++phase) {
            for (int axis = 0; axis < kAxes; ++axis) {
                for (int l = -kMaxLevel; l <= kMaxLevel; ++l) {
                    if (l == 0 && axis > 0)
                        continue;
                    State s;
                    s.phase = static_cast<TaskPhase>(phase);
                    s.levels[static_cast<std::size_t>(axis)] = static_cast<std::int8_t>(l);
                    keys.insert(s.key());
                    ++count;
                }
            }
        }
        QCOMPARE(static_cast<int>(keys.size()), count);
    }

    void badKeysRefused_data()
    {
        QTest::addColumn<quint32>("key");
        QTest::newRow("phase 3") << quint32(0x03888888u);
        QTest::newRow("level -8 (nibble 0)") << quint32(0x00888880u);
        QTest::newRow("level +6 (nibble 14)") << quint32(0x0088888Eu);
        QTest::newRow("no-state sentinel") << quint32(kNoStateKey);
    }
    void badKeysRefused()
    {
        QFETCH(quint32, key);
        QVERIFY(!State::fromKey(key).has_value());
    }

    void toStringNamesAxes()
    {
        State s;
        s.phase = TaskPhase::FineMotion;
        s.levels = {2, 0, -3, 0, 1, 0};
        QCOMPARE(s.toString(), QStringLiteral("fine-motion Fx+2 Fy0 Fz-3 Mx0 My+1 Mz0"));
    }

    void moveCodesAndNames_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("steps");
        QTest::addColumn<QString>("name");
        QTest::newRow("+X") << int(MoveKind::PlusX) << 1 << QStringLiteral("+X");
        QTest::newRow("-Y×2") << int(MoveKind::MinusY) << 2 << QStringLiteral("-Y×2");
        QTest::newRow("+T") << int(MoveKind::PlusTheta) << 1 << QStringLiteral("+T");
        QTest::newRow("-T×15") << int(MoveKind::MinusTheta) << 15 << QStringLiteral("-T×15");
        QTest::newRow("insert") << int(MoveKind::InsertZ) << 1 << QStringLiteral("+Z");
        QTest::newRow("retract") << int(MoveKind::RetractZ) << 3 << QStringLiteral("-Z×3");
        QTest::newRow("approach") << int(MoveKind::GuardedApproach) << 1 << QStringLiteral("approach");
        QTest::newRow("free insert") << int(MoveKind::GuardedInsert) << 1 << QStringLiteral("free-insert");
    }
    void moveCodesAndNames()
    {
        QFETCH(int, kind);
        QFETCH(int, steps);
        QFETCH(QString, name);
        const Move m(static_cast<MoveKind>(kind), steps);
        QVERIFY(m.isValid());
        QCOMPARE(m.name(), name);
        QCOMPARE(Move::parse(name), std::optional<Move>(m));
        QCOMPARE(Move::fromCode(m.code()), std::optional<Move>(m));
    }

    void badMoves()
    {
        QVERIFY(!Move::fromCode(0).has_value()); // None
        QVERIFY(!Move::fromCode(0x10).has_value()); // +X with 0 steps
        QVERIFY(!Move::fromCode(0x92).has_value()); // guarded approach ×2
        QVERIFY(!Move::fromCode(0xB1).has_value()); // kind 11
        QVERIFY(!Move::parse(QStringLiteral("+Q")).has_value());
        QVERIFY(!Move::parse(QStringLiteral("+Xx0")).has_value());
        QVERIFY(!Move::parse(QStringLiteral("+X×16")).has_value());
        QCOMPARE(Move::parse(QStringLiteral("+Xx2")), std::optional<Move>(Move(MoveKind::PlusX, 2)));
    }

    void oppositeAndDelta()
    {
        const Increments inc;
        QCOMPARE(Move(MoveKind::PlusX, 2).opposite(), Move(MoveKind::MinusX, 2));
        QCOMPARE(Move(MoveKind::InsertZ).opposite(), Move(MoveKind::RetractZ));
        QCOMPARE(Move(MoveKind::GuardedApproach).opposite(), Move(MoveKind::GuardedApproach));
        QCOMPARE(Move(MoveKind::MinusY, 2).delta(inc).y, -1.0e-3);
        QCOMPARE(Move(MoveKind::InsertZ).delta(inc).z, -0.4e-3); // down, into the hole
        QVERIFY(qFuzzyCompare(Move(MoveKind::PlusTheta).delta(inc).theta, 3.14159265358979323846 / 180.0));
        QCOMPARE(Move(MoveKind::GuardedInsert).delta(inc), sc::core::cell::Pose {});
    }
};

QTEST_GUILESS_MAIN(TestState)
#include "tst_state.moc"
