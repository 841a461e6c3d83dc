#pragma once

#include <QByteArray>
#include <QCryptographicHash>

namespace sc::core::access {

/**
 * @brief PBKDF2 (RFC 8018) with HMAC over a QCryptographicHash algorithm.
 *
 * QPasswordDigestor does the same but lives in QtNetwork, which core does not link; this is the
 * standard construction over Qt Core, checked against the RFC 6070 and RFC 7914 test vectors.
 */
class Pbkdf2
{
public:
    /// The first @p keyLength bytes of the derived key DK (RFC 8018 §5.2); an @p iterations below 1
    /// counts as 1.
    static QByteArray derive(QCryptographicHash::Algorithm algorithm, const QByteArray &password,
                             const QByteArray &salt, int iterations, int keyLength);
};

} // namespace sc::core::access
