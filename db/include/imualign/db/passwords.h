#pragma once
// Password hashing for the station's users: PBKDF2 (RFC 8018) with
// HMAC-SHA256, a random salt per password and the iteration count stored with
// the hash, so the count can be raised later without invalidating old rows.
// QtCore only (QCryptographicHash); no password is ever stored or logged.

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

namespace imualign::db {

// PBKDF2-HMAC-SHA256 of `password` with `salt`: `key_bytes` bytes of derived
// key. Preconditions: iterations >= 1, key_bytes >= 1 (else empty).
QByteArray pbkdf2HmacSha256(QByteArrayView password, QByteArrayView salt, int iterations, int key_bytes);

// Equal length and content, in time that depends on the length only (no
// early exit on the first differing byte).
bool constantTimeEqual(QByteArrayView a, QByteArrayView b);

inline constexpr int kPasswordIterations = 200000;  // about 0.3 s here; stored per user
inline constexpr int kMinPasswordIterations = 100000;
inline constexpr int kSaltBytes = 16;
inline constexpr int kHashBytes = 32;
inline constexpr int kMinPasswordChars = 8;
inline constexpr int kMaxPasswordChars = 1024;
inline const QString kPasswordAlgorithm = QStringLiteral("pbkdf2-hmac-sha256");

struct PasswordHash {
    QByteArray salt;
    int iterations = 0;
    QByteArray hash;   // kHashBytes
};

// The password's bytes as hashed: UTF-8 of its Unicode NFC form, so the same
// password typed on two keyboards (composed or decomposed accents) matches.
QByteArray passwordBytes(const QString &password);

// Why `password` cannot be used (too short, too long), empty when it can.
QString passwordProblem(const QString &password);

// A new salt from the system's random source and the derived key.
PasswordHash hashPassword(const QString &password, int iterations = kPasswordIterations);

// Recomputes with the stored salt and count, compares in constant time.
bool verifyPassword(const QString &password, const PasswordHash &stored);

}  // namespace imualign::db
