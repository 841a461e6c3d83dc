// The bounded ring between the worker and its readers: each sample read exactly once by a
// reader that keeps its index, overwrites counted, the time window, clear.
#include "core/live/WrenchBuffer.h"

#include <QTest>

#include <thread>

using namespace sc::core::live;

namespace {
WrenchSample at(std::uint32_t i)
{
    WrenchSample s;
    s.sequence = i;
    s.timeS = i * 0.001;
    s.wrench.v[2] = -static_cast<double>(i);
    return s;
}
} // namespace

class TstWrenchBuffer : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void readFromKeepsPlace()
    {
        WrenchBuffer b(10);
        std::uint64_t next = 0, missed = 99;
        QVERIFY(b.readFrom(0, next, &missed).empty());
        QCOMPARE(next, std::uint64_t(0));
        QCOMPARE(missed, std::uint64_t(0));
        for (std::uint32_t i = 0; i < 4; ++i)
            b.push(at(i));
        auto got = b.readFrom(next, next, &missed);
        QCOMPARE(got.size(), std::size_t(4));
        QCOMPARE(got.back().sequence, 3u);
        QCOMPARE(next, std::uint64_t(4));
        b.push(at(4));
        got = b.readFrom(next, next, &missed);
        QCOMPARE(got.size(), std::size_t(1));
        QCOMPARE(got.front().sequence, 4u);
    }

    void overwriteCounted()
    {
        WrenchBuffer b(10);
        std::vector<WrenchSample> batch;
        for (std::uint32_t i = 0; i < 25; ++i)
            batch.push_back(at(i));
        b.push(batch); // one push larger than the ring
        QCOMPARE(b.size(), std::size_t(10));
        QCOMPARE(b.totalPushed(), std::uint64_t(25));
        QCOMPARE(b.overwritten(), std::uint64_t(15));
        std::uint64_t next = 0, missed = 0;
        auto got = b.readFrom(0, next, &missed);
        QCOMPARE(missed, std::uint64_t(15));
        QCOMPARE(got.size(), std::size_t(10));
        QCOMPARE(got.front().sequence, 15u);
        QCOMPARE(got.back().sequence, 24u);
    }

    void windowBySampleTime()
    {
        WrenchBuffer b(1000);
        for (std::uint32_t i = 0; i <= 500; ++i)
            b.push(at(i)); // 0 … 0.5 s
        const auto w = b.window(0.1);
        QVERIFY(!w.empty());
        QCOMPARE(w.back().sequence, 500u);
        QVERIFY(w.back().timeS - w.front().timeS <= 0.1 + 1e-12);
        QVERIFY(w.size() >= 100 && w.size() <= 101);
        b.clear();
        QVERIFY(b.window(1.0).empty());
        QCOMPARE(b.totalPushed(), std::uint64_t(501)); // indices keep running
    }

    void concurrentWriterReaderLosesNothing()
    {
        WrenchBuffer b(256);
        constexpr std::uint32_t kTotal = 200000;
        std::thread writer([&b] {
            for (std::uint32_t i = 0; i < kTotal; ++i)
                b.push(at(i));
        });
        std::uint64_t next = 0, missedTotal = 0, seen = 0;
        std::uint32_t expected = 0;
        bool ordered = true;
        while (next < kTotal) {
            std::uint64_t missed = 0;
            const auto got = b.readFrom(next, next, &missed);
            missedTotal += missed;
            expected += static_cast<std::uint32_t>(missed);
            for (const auto &s : got) {
                ordered = ordered && s.sequence == expected;
                ++expected;
            }
            seen += got.size();
        }
        writer.join();
        QVERIFY(ordered);
        QCOMPARE(seen + missedTotal, std::uint64_t(kTotal)); // every sample read once or counted as missed
        QCOMPARE(missedTotal <= b.overwritten(), true);
    }
};

QTEST_GUILESS_MAIN(TstWrenchBuffer)
#include "tst_wrenchbuffer.moc"
