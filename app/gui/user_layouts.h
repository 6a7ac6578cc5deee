#pragma once
// The users' own layouts (LayoutStore's first place), kept in memory on the GUI thread and
// written to their file on a thread of their own. QSettings writes a file through QSaveFile,
// which syncs it to the disk, and with a session being recorded that sync waited up to 0.1 s
// (leme-soak: a bound widget's dock closed, 106 ms with 2 on the CPU, in the settings write
// that forgets its binding). The GUI thread must never wait on the disk, nor on a QSettings of
// the same file, which holds its lock while it syncs; so the layouts have a file of their own,
// `layouts.ini` beside the user's settings file, which only the writer opens after the first
// read. Each write is the whole file, atomically replaced: a power cut leaves the previous one.

#include <QMap>
#include <QString>
#include <QStringList>
#include <QVariant>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace leme::gui {

class UserLayouts {
  public:
    // The process's one, read from its file at the first call (GUI thread).
    static UserLayouts& instance();
    ~UserLayouts();
    UserLayouts(const UserLayouts&) = delete;
    UserLayouts& operator=(const UserLayouts&) = delete;

    // Keys as QSettings names them ("layouts/<scenario>/plots/1/series").
    bool contains(const QString& key) const { return values_.contains(key); }
    QVariant value(const QString& key) const { return values_.value(key); }
    // A change is written only after changesComplete(), so a change of several keys that
    // belong together is never written half done.
    void setValue(const QString& key, const QVariant& value);
    // `key` and every key under it.
    void remove(const QString& key);
    // What was changed is whole: it is written at the end of this turn of the event loop (at
    // once in a process without one).
    void changesComplete();
    // The keys under `group`, without it.
    QStringList keysUnder(const QString& group) const;

    QString fileName() const { return file_; }
    // Waits until everything set so far is in the file.
    void waitForWrites();

  private:
    UserLayouts();
    void read();
    void handOver();  // the whole set, to the writer
    void writeLoop();
    void stop();

    QMap<QString, QVariant> values_;  // GUI thread, as the two flags
    bool dirty_ = false;              // changed since the last hand-over
    bool handOverQueued_ = false;
    QString file_;
    std::mutex mutex_;  // guards what follows
    std::condition_variable wake_;
    std::optional<QMap<QString, QVariant>> pending_;
    bool writing_ = false;
    bool stopping_ = false;
    std::thread writer_;
};

}  // namespace leme::gui
