#pragma once
// The token every connection presents. Generated at start (32 random bytes from the system's
// generator, hex) into a file only the user can read, or read from a file that already holds one,
// so a script can start the server and hand the token to its clients.

#include <QString>

namespace leme::remote {

QString generateToken();

// Reads the token in `path` if the file exists (the first line, trimmed), else generates one and
// writes it with mode 0600. False with a message naming the file when it cannot.
bool loadOrCreateToken(const QString& path, QString& token, QString& error);

// Generates a token into `path`, which must not exist yet (mode 0600). For a file serve names
// itself in a shared folder: one that is already there may be someone else's, token and all.
bool createTokenFile(const QString& path, QString& token, QString& error);

// Compares in time independent of where they first differ.
bool tokensEqual(const QString& a, const QString& b);

}  // namespace leme::remote
