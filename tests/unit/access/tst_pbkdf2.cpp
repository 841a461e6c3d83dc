#include "core/access/PasswordHash.h"
#include "core/access/Pbkdf2.h"

#include <QTest>

using sc::core::access::PasswordHash;
using sc::core::access::Pbkdf2;

/// @brief PBKDF2 against the published test vectors, and the stored digest format.
class TestPbkdf2 : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void vectors_data()
    {
        QTest::addColumn<int>("algorithm");
        QTest::addColumn<QByteArray>("password");
        QTest::addColumn<QByteArray>("salt");
        QTest::addColumn<int>("iterations");
        QTest::addColumn<QByteArray>("expectedHex");
        const int sha1 = int(QCryptographicHash::Sha1);
        const int sha256 = int(QCryptographicHash::Sha256);
        // RFC 6070
        QTest::newRow("rfc6070 c=1") << sha1 << QByteArray("password") << QByteArray("salt") << 1
                                     << QByteArray("0c60c80f961f0e71f3a9b524af6012062fe037a6");
        QTest::newRow("rfc6070 c=2") << sha1 << QByteArray("password") << QByteArray("salt") << 2
                                     << QByteArray("ea6c014dc72d6f8ccd1ed92ace1d41f0d8de8957");
        QTest::newRow("rfc6070 c=4096") << sha1 << QByteArray("password") << QByteArray("salt") << 4096
                                        << QByteArray("4b007901b765489abead49d926f721d065a429c1");
        QTest::newRow("rfc6070 long") << sha1 << QByteArray("passwordPASSWORDpassword")
                                      << QByteArray("saltSALTsaltSALTsaltSALTsaltSALTsalt") << 4096
                                      << QByteArray("3d2eec4fe41c849b80c8d83662c0e44a8b291a964cf2f07038");
        QTest::newRow("rfc6070 nul") << sha1 << QByteArray("pass\0word", 9) << QByteArray("sa\0lt", 5) << 4096
                                     << QByteArray("56fa6aa75548099dcc37d7f03425e0c3");
        // PBKDF2-HMAC-SHA256
        QTest::newRow("sha256 c=1")
            << sha256 << QByteArray("password") << QByteArray("salt") << 1
            << QByteArray("120fb6cffcf8b32c43e7225256c4f837a86548c92ccc35480805987cb70be17b");
        QTest::newRow("sha256 c=4096")
            << sha256 << QByteArray("password") << QByteArray("salt") << 4096
            << QByteArray("c5e478d59288c841aa530db6845c4c8d962893a001ce4e11a4963873aa98134a");
        // RFC 7914 §11 (two blocks of output)
        QTest::newRow("rfc7914 c=1")
            << sha256 << QByteArray("passwd") << QByteArray("salt") << 1
            << QByteArray("55ac046e56e3089fec1691c22544b605f94185216dde0465e68b9d57c20dacbc"
                          "49ca9cccf179b645991664b39d77ef317c71b845b1e30bd509112041d3a19783");
    }

    void vectors()
    {
        QFETCH(int, algorithm);
        QFETCH(QByteArray, password);
        QFETCH(QByteArray, salt);
        QFETCH(int, iterations);
        QFETCH(QByteArray, expectedHex);
        const QByteArray key = Pbkdf2::derive(QCryptographicHash::Algorithm(algorithm), password, salt,
                                              iterations, int(expectedHex.size() / 2));
        QCOMPARE(key.toHex(), expectedHex);
    }

    void storedDigestVerifies()
    {
        const QString stored = PasswordHash::make(QStringLiteral("correct horse"), 1000);
        QVERIFY(stored.startsWith(QStringLiteral("pbkdf2-sha256$1000$")));
        QVERIFY(PasswordHash::verify(QStringLiteral("correct horse"), stored));
        QVERIFY(!PasswordHash::verify(QStringLiteral("correct horsE"), stored));
        // Salted: the same password twice gives two different digests.
        QVERIFY(stored != PasswordHash::make(QStringLiteral("correct horse"), 1000));
    }

    void defaultIterationCountIsHigh()
    {
        QVERIFY(PasswordHash::kDefaultIterations >= 600000);
        QVERIFY(PasswordHash::make(QStringLiteral("x"), PasswordHash::kDefaultIterations)
                    .contains(QStringLiteral("$600000$")));
    }

    void malformedDigestsNeverVerify_data()
    {
        QTest::addColumn<QString>("stored");
        QTest::newRow("empty") << QString();
        QTest::newRow("other scheme") << QStringLiteral("md5$1$c2FsdA==$AAAA");
        QTest::newRow("missing part") << QStringLiteral("pbkdf2-sha256$1000$c2FsdA==");
        QTest::newRow("zero iterations") << QStringLiteral("pbkdf2-sha256$0$c2FsdA==$AAAA");
        QTest::newRow("absurd iterations") << QStringLiteral("pbkdf2-sha256$999999999$c2FsdA==$AAAA");
        QTest::newRow("not a number") << QStringLiteral("pbkdf2-sha256$many$c2FsdA==$AAAA");
        QTest::newRow("empty salt") << QStringLiteral("pbkdf2-sha256$10$$AAAA");
    }

    void malformedDigestsNeverVerify()
    {
        QFETCH(QString, stored);
        QVERIFY(!PasswordHash::verify(QStringLiteral("anything"), stored));
    }
};

QTEST_GUILESS_MAIN(TestPbkdf2)
#include "tst_pbkdf2.moc"
