#include "core/access/Session.h"
#include "core/assembly/Campaign.h"
#include "core/device/CancelToken.h"
#include "core/learning/TuningProfile.h"
#include "core/learning/TuningProfileJson.h"
#include "core/profiles/ProfileReference.h"
#include "core/profiles/ProfileStore.h"
#include "core/profiles/WhatIf.h"
#include "core/storage/Database.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core;
using namespace sc::core::profiles;
using sc::core::learning::TuningProfile;

/// @brief Profiles named on a command line (NAME, NAME@VERSION, FILE), and what-if learning's
/// wrapper over the campaign.
class TestProfileReference : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void parsesNames_data()
    {
        QTest::addColumn<QString>("spec");
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("version"); // 0: none
        QTest::addColumn<bool>("ok");
        QTest::newRow("plain") << QStringLiteral("line-3") << QStringLiteral("line-3") << 0 << true;
        QTest::newRow("versioned") << QStringLiteral("line-3@4") << QStringLiteral("line-3") << 4 << true;
        QTest::newRow("zero") << QStringLiteral("line-3@0") << QString() << 0 << false;
        QTest::newRow("letters") << QStringLiteral("line-3@v2") << QString() << 0 << false;
    }
    void parsesNames()
    {
        QFETCH(QString, spec);
        QFETCH(QString, name);
        QFETCH(int, version);
        QFETCH(bool, ok);
        auto parsed = ProfileReference::parseName(spec);
        QCOMPARE(bool(parsed), ok);
        if (!ok) {
            QCOMPARE(parsed.error().field, QStringLiteral("version"));
            return;
        }
        QCOMPARE(parsed->first, name);
        QCOMPARE(parsed->second.value_or(0), version);
    }

    void resolvesFilesAndStoredProfiles()
    {
        QTemporaryDir dir;
        auto db = storage::Database::open(dir.filePath(QStringLiteral("ref.db")));
        QVERIFY(db);
        ProfileStore store(**db);
        TuningProfile p;
        p.name = QStringLiteral("stored");
        QVERIFY(store.save(p, access::Session::accessControlDisabled()));
        p.fz.lower = -20.0;
        QVERIFY(store.save(p, access::Session::accessControlDisabled()));

        auto latest = ProfileReference::resolve(QStringLiteral("stored"), &store);
        QVERIFY(latest);
        QCOMPARE(latest->fz.lower, -20.0);
        auto first = ProfileReference::resolve(QStringLiteral("stored@1"), &store);
        QVERIFY(first);
        QCOMPARE(first->fz.lower, -30.0);

        const QString file = dir.filePath(QStringLiteral("p.json"));
        QVERIFY(learning::TuningProfileJson::write(file, p));
        auto fromFile = ProfileReference::resolve(file, nullptr);
        QVERIFY(fromFile);
        QCOMPARE(fromFile->name, QStringLiteral("stored"));

        auto missingFile = ProfileReference::resolve(dir.filePath(QStringLiteral("nope.json")), &store);
        QVERIFY(!missingFile);
        QVERIFY(missingFile.error().file.endsWith(QStringLiteral("nope.json")));
        QVERIFY(!ProfileReference::resolve(QStringLiteral("stored"), nullptr));
    }

    void theBuiltInDefaultResolvesUntilOneIsStored()
    {
        QTemporaryDir dir;
        auto db = storage::Database::open(dir.filePath(QStringLiteral("builtin.db")));
        QVERIFY(db);
        ProfileStore store(**db);
        const QString name = TuningProfile {}.name;
        auto builtIn = ProfileReference::resolve(name, &store);
        QVERIFY2(builtIn, qPrintable(builtIn ? QString() : builtIn.error().toString()));
        QCOMPARE(builtIn->fz.lower, TuningProfile {}.fz.lower);
        QVERIFY(ProfileReference::resolve(name + QStringLiteral("@1"), &store));
        QVERIFY(!ProfileReference::resolve(name + QStringLiteral("@2"), &store));
        QVERIFY(!ProfileReference::resolve(QStringLiteral("other"), &store));
        // A stored profile of the same name is what the name means from then on.
        TuningProfile p;
        p.fz.lower = -20.0;
        QVERIFY(store.save(p, access::Session::accessControlDisabled()));
        auto stored = store.getOrBuiltIn(name);
        QVERIFY(stored);
        QVERIFY(!stored->info.builtIn);
        QCOMPARE(stored->profile.fz.lower, -20.0);
    }

    void whatIfComparesOnTheSameParts()
    {
        TuningProfile candidate;
        candidate.name = QStringLiteral("candidate");
        int calls = 0;
        auto same = WhatIf::run(TuningProfile {}, TuningProfile {}, 3, 5, [&](int done, int total) {
            ++calls;
            QCOMPARE(total, 6);
            QCOMPARE(done, calls);
        });
        QVERIFY2(same, qPrintable(same ? QString() : same.error().toString()));
        QCOMPARE(calls, 6);
        QCOMPARE(same->candidate.moves.size(), std::size_t(3));
        QCOMPARE(same->candidate.moves, same->active.moves); // same profile, same parts
        QCOMPARE(same->toJson().value(QStringLiteral("seed")).toString(), QStringLiteral("5"));

        candidate.increments.xy = -1.0;
        auto bad = WhatIf::run(candidate, TuningProfile {}, 3, 5);
        QVERIFY(!bad);
        QCOMPARE(bad.error().field, QStringLiteral("increments.xy_mm"));
    }

    void whatIfStopsWhenCancelled()
    {
        // Cancelled from the progress callback after the second assembly: no third one starts.
        sc::core::device::CancelToken cancel;
        int calls = 0;
        auto stopped = WhatIf::run(
            TuningProfile {}, TuningProfile {}, 3, 5,
            [&](int done, int) {
                ++calls;
                if (done == 2)
                    cancel.cancel();
            },
            &cancel);
        QVERIFY(!stopped);
        QCOMPARE(stopped.error().message,
                 QString::fromLatin1(sc::core::assembly::Campaign::kCancelledMessage));
        QCOMPARE(calls, 2);
    }
};

QTEST_GUILESS_MAIN(TestProfileReference)
#include "tst_profilereference.moc"
