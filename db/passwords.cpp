#include "imualign/db/passwords.h"

#include <QCryptographicHash>
#include <QRandomGenerator>

namespace imualign::db {

QByteArray pbkdf2HmacSha256(QByteArrayView password, QByteArrayView salt, int iterations, int key_bytes)
{
    if (iterations < 1 || key_bytes < 1)
        return {};
    constexpr int kBlock = 64;  // SHA-256 block size
    constexpr int kOut = 32;
    // HMAC (RFC 2104): the key padded to one block, XORed with ipad / opad.
    QByteArray key = password.size() > kBlock ? QCryptographicHash::hash(password, QCryptographicHash::Sha256)
                                              : password.toByteArray();
    key.resize(kBlock, '\0');
    QByteArray ipad(kBlock, '\0'), opad(kBlock, '\0');
    for (int i = 0; i < kBlock; ++i) {
        ipad[i] = char(key[i] ^ 0x36);
        opad[i] = char(key[i] ^ 0x5c);
    }
    key.fill('\0');
    QCryptographicHash inner(QCryptographicHash::Sha256), outer(QCryptographicHash::Sha256);
    auto hmac = [&](QByteArrayView message) {
        inner.reset();
        inner.addData(ipad);
        inner.addData(message);
        outer.reset();
        outer.addData(opad);
        outer.addData(inner.resultView());
        return outer.result();
    };
    QByteArray derived;
    derived.reserve(key_bytes + kOut);
    for (quint32 block = 1; derived.size() < key_bytes; ++block) {
        QByteArray first = salt.toByteArray();
        first.append(char(block >> 24)).append(char(block >> 16)).append(char(block >> 8)).append(char(block));
        QByteArray u = hmac(first);
        QByteArray t = u;
        for (int i = 1; i < iterations; ++i) {
            u = hmac(u);
            for (int j = 0; j < kOut; ++j)
                t[j] = char(t[j] ^ u[j]);
        }
        derived += t;
    }
    ipad.fill('\0');
    opad.fill('\0');
    derived.truncate(key_bytes);
    return derived;
}

bool constantTimeEqual(QByteArrayView a, QByteArrayView b)
{
    if (a.size() != b.size())
        return false;
    unsigned char diff = 0;
    for (qsizetype i = 0; i < a.size(); ++i)
        diff |= static_cast<unsigned char>(a[i] ^ b[i]);
    // volatile: keep the compiler from turning the loop into an early exit.
    volatile unsigned char result = diff;
    return result == 0;
}

QByteArray passwordBytes(const QString &password) { return password.normalized(QString::NormalizationForm_C).toUtf8(); }

QString passwordProblem(const QString &password)
{
    if (password.size() < kMinPasswordChars)
        return QStringLiteral("the password is %1 characters long, at least %2 are needed").arg(password.size()).arg(kMinPasswordChars);
    if (password.size() > kMaxPasswordChars)
        return QStringLiteral("the password is longer than %1 characters").arg(kMaxPasswordChars);
    return {};
}

PasswordHash hashPassword(const QString &password, int iterations)
{
    PasswordHash h;
    h.iterations = iterations;
    h.salt.resize(kSaltBytes);
    QRandomGenerator::system()->generate(reinterpret_cast<quint32 *>(h.salt.data()),
                                         reinterpret_cast<quint32 *>(h.salt.data() + kSaltBytes));
    h.hash = pbkdf2HmacSha256(passwordBytes(password), h.salt, iterations, kHashBytes);
    return h;
}

bool verifyPassword(const QString &password, const PasswordHash &stored)
{
    if (stored.iterations < 1 || stored.hash.size() != kHashBytes || stored.salt.isEmpty())
        return false;
    return constantTimeEqual(pbkdf2HmacSha256(passwordBytes(password), stored.salt, stored.iterations, kHashBytes), stored.hash);
}

}  // namespace imualign::db
