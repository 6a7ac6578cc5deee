#include "remote/access_token.h"

#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>

namespace leme::remote {

QString generateToken() {
    QByteArray bytes(32, '\0');
    for (char& b : bytes) b = static_cast<char>(QRandomGenerator::system()->bounded(256));
    return QString::fromLatin1(bytes.toHex());
}

bool loadOrCreateToken(const QString& path, QString& token, QString& error) {
    QFile file(path);
    if (QFileInfo::exists(path)) {
        if (!file.open(QIODevice::ReadOnly)) {
            error = QStringLiteral("--token-file %1: cannot read").arg(path);
            return false;
        }
        token = QString::fromUtf8(file.readLine()).trimmed();
        if (token.size() < 16) {
            error = QStringLiteral("--token-file %1:1: the token must be at least 16 characters")
                        .arg(path);
            return false;
        }
        return true;
    }
    return createTokenFile(path, token, error);
}

bool createTokenFile(const QString& path, QString& token, QString& error) {
    QFile file(path);
    token = generateToken();
    // Created with owner-only permissions before anything is written, so it is never readable;
    // NewOnly (O_EXCL) refuses a file or a symbolic link already there.
    if (!file.open(QIODevice::WriteOnly | QIODevice::NewOnly,
                   QFileDevice::ReadOwner | QFileDevice::WriteOwner) ||
        file.write(token.toLatin1() + '\n') < 0 || !file.flush()) {
        error = QStringLiteral("--token-file %1: cannot create (%2)").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool tokensEqual(const QString& a, const QString& b) {
    const QByteArray x = a.toUtf8();
    const QByteArray y = b.toUtf8();
    if (x.size() != y.size()) return false;
    unsigned char difference = 0;
    for (qsizetype i = 0; i < x.size(); ++i) {
        difference |= static_cast<unsigned char>(x[i] ^ y[i]);
    }
    return difference == 0;
}

}  // namespace leme::remote
