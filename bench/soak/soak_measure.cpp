#include "bench/soak/soak_measure.h"

#include <QElapsedTimer>
#include <QFile>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <set>
#include <string>

#if defined(__SANITIZE_ADDRESS__)  // GCC
#define LEME_SOAK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang
#define LEME_SOAK_ASAN 1
#endif
#endif
#ifdef LEME_SOAK_ASAN
#include <cstddef>
// sanitizer/allocator_interface.h's declaration (GCC does not ship that header; libasan has it).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#else
#include <malloc.h>
#endif

namespace leme::soak {

long readStatusKb(const char* key) {
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly | QIODevice::Text)) return -1;
    const QByteArray wanted = QByteArray(key) + ':';
    for (const QByteArray& line : status.readAll().split('\n')) {
        if (line.startsWith(wanted))
            return line.mid(wanted.size()).trimmed().split(' ')[0].toLong();
    }
    return -1;
}

long heapInUseKb() {
#ifdef LEME_SOAK_ASAN
    return static_cast<long>(__sanitizer_get_current_allocated_bytes() / 1024);
#else
    const struct mallinfo2 info = mallinfo2();  // every arena: small blocks and mmapped ones
    return static_cast<long>((info.uordblks + info.hblkhd) / 1024);
#endif
}

long allocatorFreeKb() {
#ifdef LEME_SOAK_ASAN
    return -1;
#else
    return static_cast<long>(mallinfo2().fordblks / 1024);
#endif
}

long residentAfterTrimKb() {
#ifdef LEME_SOAK_ASAN
    return -1;
#else
    malloc_trim(0);
    return readStatusKb("VmRSS");
#endif
}

namespace {
int qtWarnings = 0;
std::set<std::string> warningTexts;
}  // namespace

void messageHandler(QtMsgType type, const QMessageLogContext&, const QString& message) {
    if (type == QtDebugMsg || type == QtInfoMsg) return;
    ++qtWarnings;
    const std::string text = message.toStdString();
    // Each distinct text once (bounded), so a repeated warning cannot grow the soak itself.
    if (warningTexts.size() < 50 && warningTexts.insert(text).second)
        std::fprintf(stderr, "soak: qt %s: %s\n", type == QtWarningMsg ? "warning" : "critical",
                     text.c_str());
    if (type == QtFatalMsg) std::abort();
}

int qtWarningCount() { return qtWarnings; }

}  // namespace leme::soak
