#include "core/access/PasswordHash.h"

#include "core/access/Pbkdf2.h"

#include <QRandomGenerator>
#include <QStringList>

namespace sc::core::access {

namespace {
const QString kScheme = QStringLiteral("pbkdf2-sha256");
constexpr int kMaxIterations = 100000000;
} // namespace

QString PasswordHash::make(const QString &password, int iterations)
{
    QByteArray salt(kSaltBytes, '\0');
    QRandomGenerator::system()->fillRange(reinterpret_cast<quint32 *>(salt.data()), kSaltBytes / 4);
    const QByteArray digest
        = Pbkdf2::derive(QCryptographicHash::Sha256, password.toUtf8(), salt, iterations, kDigestBytes);
    return QStringList {kScheme, QString::number(iterations), QString::fromLatin1(salt.toBase64()),
                        QString::fromLatin1(digest.toBase64())}
        .join(QLatin1Char('$'));
}

bool PasswordHash::verify(const QString &password, const QString &stored)
{
    const QStringList parts = stored.split(QLatin1Char('$'));
    if (parts.size() != 4 || parts[0] != kScheme)
        return false;
    bool ok = false;
    const int iterations = parts[1].toInt(&ok);
    if (!ok || iterations < 1 || iterations > kMaxIterations)
        return false;
    const QByteArray salt = QByteArray::fromBase64(parts[2].toLatin1());
    const QByteArray expected = QByteArray::fromBase64(parts[3].toLatin1());
    if (salt.isEmpty() || expected.isEmpty())
        return false;
    const QByteArray actual = Pbkdf2::derive(QCryptographicHash::Sha256, password.toUtf8(), salt, iterations,
                                             int(expected.size()));
    unsigned char diff = 0;
    for (qsizetype i = 0; i < expected.size(); ++i)
        diff |= static_cast<unsigned char>(actual[i] ^ expected[i]);
    return diff == 0;
}

} // namespace sc::core::access
