// The cancel token's wait: a cancelled token returns at once, a cancel from another thread wakes
// a waiter, an uncancelled token times out and a cleared one waits again. The waits asked for
// are an hour long: a wait that did not end on the token would fail on the test's timeout, so
// nothing here measures time.
#include "core/device/CancelToken.h"

#include <QTest>

#include <thread>

using sc::core::device::CancelToken;

namespace {

constexpr int kHourMs = 3600 * 1000;

} // namespace

class TstCancelToken : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void cancelledTokenDoesNotWait()
    {
        CancelToken token;
        token.cancel();
        const CancelToken &observer = token; // holders that only observe may wait on it
        QVERIFY(observer.isCancelled());
        QVERIFY(observer.waitFor(kHourMs));
    }

    void cancelFromAnotherThreadWakesTheWait()
    {
        CancelToken token;
        // Whether the cancel lands before or during the wait, the wait ends on it.
        std::thread eStop([&token] { token.cancel(); });
        const bool cancelled = token.waitFor(kHourMs);
        eStop.join();
        QVERIFY(cancelled);
    }

    void uncancelledTokenTimesOut()
    {
        CancelToken token;
        QVERIFY(!token.waitFor(0));
        QVERIFY(!token.waitFor(1));
        token.cancel();
        token.clear(); // sticky until cleared, then a wait is a wait again
        QVERIFY(!token.isCancelled());
        QVERIFY(!token.waitFor(1));
    }
};

QTEST_GUILESS_MAIN(TstCancelToken)
#include "tst_canceltoken.moc"
