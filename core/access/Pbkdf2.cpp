#include "core/access/Pbkdf2.h"

#include <algorithm>

namespace sc::core::access {

namespace {

int blockSize(QCryptographicHash::Algorithm algorithm)
{
    switch (algorithm) {
    case QCryptographicHash::Sha384:
    case QCryptographicHash::Sha512:
        return 128;
    default:
        return 64;
    }
}

/// HMAC with the key pads computed once, so each PBKDF2 iteration costs two hash runs.
class Hmac
{
public:
    Hmac(QCryptographicHash::Algorithm algorithm, QByteArray key)
        : m_inner(algorithm)
        , m_outer(algorithm)
    {
        const int block = blockSize(algorithm);
        if (key.size() > block)
            key = QCryptographicHash::hash(key, algorithm);
        key.resize(block, '\0');
        m_innerPad = key;
        m_outerPad = key;
        for (int i = 0; i < block; ++i) {
            m_innerPad[i] = char(m_innerPad[i] ^ 0x36);
            m_outerPad[i] = char(m_outerPad[i] ^ 0x5c);
        }
    }

    QByteArray mac(const QByteArray &message)
    {
        m_inner.reset();
        m_inner.addData(m_innerPad);
        m_inner.addData(message);
        m_outer.reset();
        m_outer.addData(m_outerPad);
        m_outer.addData(m_inner.resultView());
        return m_outer.result();
    }

private:
    QCryptographicHash m_inner;
    QCryptographicHash m_outer;
    QByteArray m_innerPad;
    QByteArray m_outerPad;
};

} // namespace

QByteArray Pbkdf2::derive(QCryptographicHash::Algorithm algorithm, const QByteArray &password,
                          const QByteArray &salt, int iterations, int keyLength)
{
    Hmac hmac(algorithm, password);
    QByteArray out;
    out.reserve(keyLength);
    for (quint32 blockIndex = 1; out.size() < keyLength; ++blockIndex) {
        QByteArray message = salt;
        message.append(char(blockIndex >> 24))
            .append(char(blockIndex >> 16))
            .append(char(blockIndex >> 8))
            .append(char(blockIndex));
        QByteArray u = hmac.mac(message);
        QByteArray t = u;
        for (int i = 1; i < iterations; ++i) {
            u = hmac.mac(u);
            for (qsizetype k = 0; k < t.size(); ++k)
                t[k] = char(t[k] ^ u[k]);
        }
        out.append(t.left(std::min<qsizetype>(t.size(), keyLength - out.size())));
    }
    return out;
}

} // namespace sc::core::access
