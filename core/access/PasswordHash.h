#pragma once

#include <QByteArray>
#include <QString>

namespace sc::core::access {

/**
 * @brief Salted PBKDF2-HMAC-SHA256 password digests in one self-describing string:
 * `pbkdf2-sha256$<iterations>$<salt base64>$<digest base64>`. The iteration count travels with
 * each digest, so it can be raised later without invalidating stored accounts.
 */
class PasswordHash
{
public:
    /// OWASP's 2023 recommendation for PBKDF2-HMAC-SHA256.
    static constexpr int kDefaultIterations = 600000;
    static constexpr int kSaltBytes = 16;
    static constexpr int kDigestBytes = 32;

    /// A new digest with a fresh random salt (two calls never give the same string); takes a
    /// visible fraction of a second at the default iterations: keep it off the GUI thread.
    static QString make(const QString &password, int iterations = kDefaultIterations);
    /// True when @p password matches @p stored (constant-time comparison); false for a
    /// malformed @p stored.
    static bool verify(const QString &password, const QString &stored);
};

} // namespace sc::core::access
