#include "app/gui/user_layouts.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace leme::gui {

namespace {
constexpr char kGroup[] = "layouts";
constexpr char kFileName[] = "layouts.ini";
}  // namespace

UserLayouts& UserLayouts::instance() {
    static UserLayouts layouts;
    return layouts;
}

UserLayouts::UserLayouts() {
    read();
    writer_ = std::thread([this] { writeLoop(); });
    // Written whole before the application's objects go (QGuiApplication's destructor runs the
    // post routines first); a process without one writes them as its statics go.
    if (QCoreApplication::instance()) qAddPostRoutine([] { instance().stop(); });
}

UserLayouts::~UserLayouts() { stop(); }

void UserLayouts::read() {
    QSettings user;
    file_ = QFileInfo(user.fileName()).absoluteDir().filePath(QString::fromLatin1(kFileName));
    if (QFileInfo::exists(file_)) {
        QSettings layouts(file_, QSettings::IniFormat);
        for (const QString& key : layouts.allKeys()) values_.insert(key, layouts.value(key));
        return;
    }
    // Before they had a file of their own, the layouts were in the user's settings file.
    user.beginGroup(QString::fromLatin1(kGroup));
    const QStringList keys = user.allKeys();
    for (const QString& key : keys) {
        values_.insert(QString::fromLatin1(kGroup) + QLatin1Char('/') + key, user.value(key));
    }
    user.endGroup();
    dirty_ = !keys.isEmpty();
    changesComplete();
}

void UserLayouts::setValue(const QString& key, const QVariant& value) {
    const auto at = values_.constFind(key);
    if (at != values_.constEnd() && at.value() == value) return;
    values_.insert(key, value);
    dirty_ = true;
}

void UserLayouts::remove(const QString& key) {
    const QString under = key + QLatin1Char('/');
    bool removed = values_.remove(key) > 0;
    for (auto it = values_.lowerBound(under); it != values_.end() && it.key().startsWith(under);) {
        it = values_.erase(it);
        removed = true;
    }
    if (removed) dirty_ = true;
}

QStringList UserLayouts::keysUnder(const QString& group) const {
    const QString under = group + QLatin1Char('/');
    QStringList keys;
    for (auto it = values_.lowerBound(under); it != values_.end() && it.key().startsWith(under);
         ++it) {
        keys << it.key().mid(under.size());
    }
    return keys;
}

void UserLayouts::changesComplete() {
    // Handed over once for all the changes of one turn of the event loop: a handed-over set is
    // shared with the writer, so the next change copies it. Never in the middle of a change of
    // several keys (a record list), or the file could hold half of it.
    if (!dirty_) return;
    QCoreApplication* application = QCoreApplication::instance();
    if (!application) return handOver();
    if (handOverQueued_) return;
    handOverQueued_ = true;
    QMetaObject::invokeMethod(
        application,
        [this] {
            handOverQueued_ = false;
            handOver();
        },
        Qt::QueuedConnection);
}

void UserLayouts::handOver() {
    if (!dirty_) return;
    dirty_ = false;
    {
        const std::lock_guard lock(mutex_);
        // The writer gets a map of its own (its keys and values still shared, with their
        // counts): a map shared with it is changed in place here once Qt sees the writer's
        // reference gone, a count Qt reads without ordering it after the writer's last read of
        // the keys (ThreadSanitizer, tsan preset: a key freed here while the writer copied it).
        pending_ = values_;
        pending_->detach();
    }
    wake_.notify_all();
}

void UserLayouts::waitForWrites() {
    handOver();
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [this] { return (!pending_ && !writing_) || stopping_; });
}

void UserLayouts::stop() {
    handOver();
    {
        const std::lock_guard lock(mutex_);
        if (!writer_.joinable()) return;
        stopping_ = true;
    }
    wake_.notify_all();
    writer_.join();
}

void UserLayouts::writeLoop() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return pending_ || stopping_; });
        if (!pending_) return;  // stopping, with everything written
        const QMap<QString, QVariant> values = *std::exchange(pending_, std::nullopt);
        writing_ = true;
        lock.unlock();
        {
            QSettings layouts(file_, QSettings::IniFormat);
            layouts.clear();
            for (auto it = values.begin(); it != values.end(); ++it)
                layouts.setValue(it.key(), it.value());
            layouts.sync();  // to a temporary, synced, then renamed over the file
        }
        lock.lock();
        writing_ = false;
        wake_.notify_all();
    }
}

}  // namespace leme::gui
