#include "core/device/Crc16.h"
#include "core/device/DaqProtocol.h"
#include "core/device/DaqStreamDecoder.h"

#include <QTest>

using namespace sc::core;
using device::Crc16;
using device::DaqProtocol;
using device::DaqStreamDecoder;

namespace {

DaqProtocol::Counts countsFor(int k)
{
    return {static_cast<std::int16_t>(k),
            static_cast<std::int16_t>(-k),
            static_cast<std::int16_t>(1000 * (k % 30)),
            std::int16_t(-32768),
            std::int16_t(32767),
            static_cast<std::int16_t>(k * 7)};
}

QByteArray frames(std::initializer_list<int> sequences)
{
    QByteArray out;
    for (int s : sequences)
        out += DaqProtocol::encodeFrame(static_cast<std::uint16_t>(s), countsFor(s));
    return out;
}

} // namespace

/// @brief DAQ byte layouts (App. B4), CRC-16/CCITT-FALSE and the resynchronising stream decoder.
class TestDaqProtocol : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void crcVectors_data()
    {
        QTest::addColumn<QByteArray>("input");
        QTest::addColumn<int>("crc");
        QTest::newRow("standard check 123456789") << QByteArray("123456789") << 0x29B1;
        QTest::newRow("empty is the init value") << QByteArray() << 0xFFFF;
        QTest::newRow("single A") << QByteArray("A") << 0xB915;
        QTest::newRow("zero byte") << QByteArray(1, '\0') << 0xE1F0;
    }
    void crcVectors()
    {
        QFETCH(QByteArray, input);
        QFETCH(int, crc);
        QCOMPARE(int(Crc16::compute(input.constData(), std::size_t(input.size()))), crc);
        QCOMPARE(Crc16::kCheckValue, std::uint16_t(0x29B1));
    }
    void crcChains()
    {
        const std::uint16_t first = Crc16::compute("1234", 4);
        QCOMPARE(Crc16::compute("56789", 5, first), Crc16::kCheckValue);
    }

    void pollAnswer_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("first");
        QTest::addColumn<int>("last");
        QTest::newRow("big-endian") << QByteArray::fromHex("0102 0000 0000 0000 0000 fffe") << 0x0102 << -2;
        QTest::newRow("extremes") << QByteArray::fromHex("8000 0000 0000 0000 0000 7fff") << -32768 << 32767;
    }
    void pollAnswer()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(int, first);
        QFETCH(int, last);
        auto counts = DaqProtocol::decodePollAnswer(bytes);
        QVERIFY(counts);
        QCOMPARE(int((*counts)[0]), first);
        QCOMPARE(int((*counts)[5]), last);
        QCOMPARE(DaqProtocol::encodePollAnswer(*counts), bytes);
    }
    void pollAnswerWrongSize_data()
    {
        QTest::addColumn<int>("size");
        QTest::addColumn<QString>("contains");
        QTest::newRow("short") << 11 << "short answer: 11 bytes";
        QTest::newRow("empty") << 0 << "short answer: 0 bytes";
        QTest::newRow("overlong") << 13 << "overlong answer: 13 bytes";
    }
    void pollAnswerWrongSize()
    {
        QFETCH(int, size);
        QFETCH(QString, contains);
        auto counts = DaqProtocol::decodePollAnswer(QByteArray(size, '\0'));
        QVERIFY(!counts);
        QVERIFY2(counts.error().message.contains(contains), qPrintable(counts.error().message));
    }

    void frameLayout()
    {
        const QByteArray f = DaqProtocol::encodeFrame(0x1234, {1, -1, 0, 0, 0, 0x7FFF});
        QCOMPARE(f.size(), DaqProtocol::kFrameSize);
        QCOMPARE(f.left(4), QByteArray::fromHex("a55a1234"));
        QCOMPARE(f.mid(4, 4), QByteArray::fromHex("0001ffff"));
        const std::uint16_t crc = Crc16::compute(f.constData() + 2, 14);
        QCOMPARE(f.right(2), QByteArray::fromHex(QByteArray::number(crc, 16).rightJustified(4, '0')));
    }

    void modeNames()
    {
        QCOMPARE(DaqProtocol::parseMode("polled"), std::optional(device::SensorMode::Polled));
        QCOMPARE(DaqProtocol::parseMode("stream"), std::optional(device::SensorMode::Streaming));
        QVERIFY(!DaqProtocol::parseMode("fast"));
    }

    // Each row: a byte stream, and what the decoder must count.
    void decoder_data()
    {
        QTest::addColumn<QByteArray>("stream");
        QTest::addColumn<int>("samples");
        QTest::addColumn<int>("lost");
        QTest::addColumn<int>("duplicated");
        QTest::addColumn<int>("corrupt");
        QTest::addColumn<int>("discarded");
        QTest::addColumn<int>("lastSequence");

        QTest::newRow("clean") << frames({1, 2, 3, 4}) << 4 << 0 << 0 << 0 << 0 << 4;
        QTest::newRow("leading garbage")
            << QByteArray("\x00\x11\x22zz", 5) + frames({7, 8}) << 2 << 0 << 0 << 0 << 5 << 8;
        QTest::newRow("garbage between frames")
            << frames({1}) + QByteArray(33, 'x') + frames({2}) << 2 << 0 << 0 << 0 << 33 << 2;
        QTest::newRow("false sync in garbage")
            << frames({1}) + QByteArray::fromHex("a55a0000") + frames({2}) << 2 << 0 << 0 << 1 << 4 << 2;
        QTest::newRow("gap of three") << frames({10, 14}) << 2 << 3 << 0 << 0 << 0 << 14;
        QTest::newRow("duplicate") << frames({1, 2, 2, 3}) << 3 << 0 << 1 << 0 << 0 << 3;
        QTest::newRow("older frame") << frames({5, 6, 4, 7}) << 3 << 0 << 1 << 0 << 0 << 7;
        QTest::newRow("wrap at 65536") << frames({65534, 65535, 0, 1}) << 4 << 0 << 0 << 0 << 0 << 65537;
        QByteArray shortFrame = frames({1}) + frames({2}).left(10) + frames({3, 4});
        QTest::newRow("short frame") << shortFrame << 3 << 1 << 0 << 1 << 10 << 4;
        QByteArray flipped = frames({1, 2, 3});
        flipped[18 + 6] = static_cast<char>(flipped[18 + 6] ^ 0x10);
        QTest::newRow("corrupt frame") << flipped << 2 << 1 << 0 << 1 << 18 << 3;
        QTest::newRow("only garbage") << QByteArray(100, '\x13') << 0 << 0 << 0 << 0 << 99 << -1;
    }
    void decoder()
    {
        QFETCH(QByteArray, stream);
        QFETCH(int, samples);
        QFETCH(int, lost);
        QFETCH(int, duplicated);
        QFETCH(int, corrupt);
        QFETCH(int, discarded);
        QFETCH(int, lastSequence);
        // The same counts whether the bytes arrive at once or one by one.
        for (const int piece : {int(stream.size()), 1, 7}) {
            DaqStreamDecoder decoder;
            std::vector<cell::RawSample> out;
            for (qsizetype i = 0; i < stream.size(); i += piece)
                decoder.feed(stream.constData() + i, std::min<qsizetype>(piece, stream.size() - i), out, 42);
            const auto s = decoder.stats();
            QCOMPARE(int(out.size()), samples);
            QCOMPARE(int(s.samples), samples);
            QCOMPARE(int(s.lost), lost);
            QCOMPARE(int(s.duplicated), duplicated);
            QCOMPARE(int(s.corrupt), corrupt);
            // A trailing non-sync byte may still wait for its successor.
            QVERIFY(int(decoder.discardedBytes()) >= discarded - 1
                    && int(decoder.discardedBytes()) <= discarded);
            if (lastSequence >= 0) {
                QCOMPARE(int(out.back().sequence), lastSequence);
                QCOMPARE(out.back().counts, countsFor(lastSequence % 65536));
                QCOMPARE(out.back().hostTimeNs, std::int64_t(42));
            }
        }
    }

    // Each row: the sequence numbers a card sends, and what the decoder must make of them. A
    // number further back than the duplicate window is the card restarting its count (a reset):
    // delivered as the new baseline, not dropped as old for up to 32768 frames.
    void sequenceJumps_data()
    {
        QTest::addColumn<QList<int>>("sent");
        QTest::addColumn<QList<int>>("delivered"); // extended sequence numbers, in order
        QTest::addColumn<int>("lost");
        QTest::addColumn<int>("duplicated");
        QTest::addColumn<int>("resets");

        QTest::newRow("reset to zero") << QList<int> {100, 101, 102, 0, 1, 2}
                                       << QList<int> {100, 101, 102, 103, 104, 105} << 0 << 0 << 1;
        QTest::newRow("reset from far ahead")
            << QList<int> {30000, 30001, 5, 6} << QList<int> {30000, 30001, 30002, 30003} << 0 << 0 << 1;
        QTest::newRow("reset, then a gap")
            << QList<int> {500, 3, 7} << QList<int> {500, 501, 505} << 3 << 0 << 1;
        QTest::newRow("two resets") << QList<int> {1000, 5, 2000, 10} << QList<int> {1000, 1001, 2996, 2997}
                                    << 1994 << 0 << 2;
        QTest::newRow("window edge: duplicate")
            << QList<int> {100, 84, 101} << QList<int> {100, 101} << 0 << 1 << 0;
        QTest::newRow("one past the window: reset")
            << QList<int> {100, 83, 84} << QList<int> {100, 101, 102} << 0 << 0 << 1;
        QTest::newRow("late frame across the wrap")
            << QList<int> {65535, 0, 65534, 1} << QList<int> {65535, 65536, 65537} << 0 << 1 << 0;
        QTest::newRow("reset across the wrap")
            << QList<int> {65530, 65531, 60000} << QList<int> {65530, 65531, 65532} << 0 << 0 << 1;
        // A restart just behind the old count cannot be told from late frames until it passes it.
        QTest::newRow("reset within the window")
            << QList<int> {10, 11, 0, 1, 12} << QList<int> {10, 11, 12} << 0 << 2 << 0;
        QTest::newRow("repeats") << QList<int> {7, 7, 7, 8} << QList<int> {7, 8} << 0 << 2 << 0;
    }
    void sequenceJumps()
    {
        QFETCH(QList<int>, sent);
        QFETCH(QList<int>, delivered);
        QFETCH(int, lost);
        QFETCH(int, duplicated);
        QFETCH(int, resets);
        DaqStreamDecoder decoder;
        std::vector<cell::RawSample> out;
        for (int s : sent) {
            const QByteArray f = DaqProtocol::encodeFrame(static_cast<std::uint16_t>(s), countsFor(s));
            decoder.feed(f.constData(), f.size(), out, 0);
        }
        QList<int> got;
        for (const auto &sample : out)
            got.append(static_cast<int>(sample.sequence));
        QCOMPARE(got, delivered);
        QCOMPARE(int(decoder.stats().samples), int(delivered.size()));
        QCOMPARE(int(decoder.stats().lost), lost);
        QCOMPARE(int(decoder.stats().duplicated), duplicated);
        QCOMPARE(int(decoder.sequenceResets()), resets);
        // The frame after a reset is the card's, not a stale one: its counts are delivered.
        if (resets > 0)
            QCOMPARE(out.back().counts, countsFor(sent.back()));
    }

    void resynchroniseForgetsSequence()
    {
        DaqStreamDecoder decoder;
        std::vector<cell::RawSample> out;
        QByteArray a = frames({1, 2});
        decoder.feed(a.constData(), a.size(), out, 0);
        decoder.resynchronise();
        QByteArray b = frames({500});
        decoder.feed(b.constData(), b.size(), out, 0);
        QCOMPARE(decoder.stats().lost, 0u);
        QCOMPARE(decoder.stats().samples, 3u);
    }
};

QTEST_GUILESS_MAIN(TestDaqProtocol)
#include "tst_daqprotocol.moc"
