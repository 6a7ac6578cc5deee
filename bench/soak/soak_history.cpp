// The scripted user on the run's history: snapshots stored and restored, sessions recorded,
// played back and branched, and the file and input dialogs those actions open, answered.

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProgressDialog>
#include <QPushButton>
#include <QSlider>
#include <QTreeWidget>
#include <cstdio>

#include "app/gui/history/history_panel.h"
#include "bench/soak/soak.h"

using namespace leme::gui;

namespace leme::soak {

QAction* Soak::actionByText(const QString& text) const {
    for (QAction* a : window_.findChildren<QAction*>()) {
        if (a->text() == text) return a;
    }
    return nullptr;
}

void Soak::answerDialogs() {
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal || !modal->isVisible()) {
        modalSinceMs_ = -1;
        return;
    }
    if (modalSinceMs_ < 0) modalSinceMs_ = wall_.elapsed();
    if (wall_.elapsed() - modalSinceMs_ > 10000 && !qobject_cast<QProgressDialog*>(modal)) {
        // Not answered in 10 s: a dialog this script does not know; closed so the run goes on.
        std::fprintf(stderr, "soak: the modal %s (%s) stayed 10 s: closed\n",
                     modal->metaObject()->className(), qPrintable(modal->windowTitle()));
        ++unexpectedDialogs_;
        modalSinceMs_ = -1;
        modal->close();
        return;
    }
    if (trace_)
        std::fprintf(stderr, "soak: modal %s (%s)\n", modal->metaObject()->className(),
                     qPrintable(modal->windowTitle()));
    if (qobject_cast<QProgressDialog*>(modal)) return;  // the window's own progress: it goes
    if (auto* files = qobject_cast<QFileDialog*>(modal)) {
        if (dialogPath_.isEmpty()) {
            files->reject();
            ++unexpectedDialogs_;
            return;
        }
        // The answer is typed into the name box until the dialog shows it, then accepted from
        // an event of its own (an overwrite question in accept() would wait for this timer,
        // which is busy here).
        if (files->selectedFiles().value(0) != dialogPath_) {
            if (trace_)
                std::fprintf(stderr, "soak: file dialog shows %s\n",
                             qPrintable(files->selectedFiles().join(QLatin1Char('|'))));
            // Typed into the name box (selectFile leaves a focused box as it is).
            if (auto* name = files->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"))) {
                name->setText(dialogPath_);
            } else {
                files->selectFile(dialogPath_);
            }
            return;
        }
        if (++dialogChecks_ < 3) return;  // the same answer shown for a few ticks: settled
        dialogChecks_ = 0;
        dialogPath_.clear();
        QPointer<QFileDialog> dialog(files);
        QTimer::singleShot(0, files, [dialog] {
            // QFileDialog::accept is protected, QDialog's is not.
            if (dialog) static_cast<QDialog*>(dialog.data())->accept();
        });
        return;
    }
    if (auto* input = qobject_cast<QInputDialog*>(modal)) {
        input->setTextValue(dialogText_);
        QPointer<QInputDialog> dialog(input);
        QTimer::singleShot(0, input, [dialog] {
            if (dialog) dialog->accept();
        });
        return;
    }
    // Anything else (a message box nobody expected) is noted and closed.
    ++unexpectedDialogs_;
    if (auto* box = qobject_cast<QMessageBox*>(modal)) {
        std::fprintf(stderr, "soak: unexpected message box: %s: %s\n",
                     qPrintable(box->windowTitle()), qPrintable(box->text()));
        if (QAbstractButton* yes = box->button(QMessageBox::Yes)) {
            yes->click();
        } else {
            box->reject();
        }
        return;
    }
    std::fprintf(stderr, "soak: unexpected modal %s, closed\n", modal->metaObject()->className());
    modal->close();
}

// File > Store snapshot…: the action, its file dialog answered with a new file.
void Soak::storeSnapshot() {
    QAction* store = actionByText(QStringLiteral("&Store snapshot…"));
    if (!store || !store->isEnabled()) return count("store", "disabled");
    const QString file = QDir(work_).filePath(
        QStringLiteral("soak-%1.lsnap").arg(++snapshotSerial_, 5, 10, QLatin1Char('0')));
    dialogPath_ = file;
    store->trigger();  // the dialog's loop runs here; answerDialogs() answers it
    dialogPath_.clear();
    snapshots_.push_back(file);
    while (int(snapshots_.size()) > kKeepSnapshots) {
        QFile::remove(snapshots_.front());
        snapshots_.erase(snapshots_.begin());
    }
    count("store");
}

// File > Restore snapshot…: MainWindow::restoreSnapshot, what the dialog's choice is given to.
void Soak::restoreSnapshot() {
    if (snapshots_.empty()) return count("restore", "none");
    // Not the oldest kept: storeSnapshot may remove that one while the restore is queued.
    const int newest = std::min(int(snapshots_.size()), kKeepSnapshots - 2);
    const QString file = snapshots_[snapshots_.size() - 1 - std::size_t(pick(newest))];
    if (!QFileInfo::exists(file)) return count("restore", "not-yet");  // the store's task queued
    window_.restoreSnapshot(file);
    count("restore");
}

// File > Record session…: the action, its folder dialog and title dialog answered.
void Soak::recordSession() {
    QAction* record = actionByText(QStringLiteral("Record s&ession…"));
    if (!record || !record->isEnabled()) return count("record", "disabled");
    // The sessions that are no longer open go (a soak at AFAP records a lot), on the soak's own
    // thread: deleting a folder of frame chunks is the soak's housekeeping, and it took tens of
    // milliseconds of the GUI thread that the lateness then blamed on "record".
    const QString open = window_.sessions()->directory();
    for (auto it = sessions_.begin(); it != sessions_.end();) {
        if (QDir(*it).absolutePath() != open) {
            housekeeping_.start([folder = *it] { QDir(folder).removeRecursively(); });
            it = sessions_.erase(it);
        } else {
            ++it;
        }
    }
    const QString folder = QDir(work_).filePath(QStringLiteral("session-%1").arg(++sessionSerial_));
    dialogPath_ = folder;
    dialogText_ = QStringLiteral("soak %1").arg(sessionSerial_);
    record->trigger();
    dialogPath_.clear();
    sessions_.push_back(folder);
    count("record");
}

// The history panel: a node selected in its tree (plays it back), then the horizon slider moved,
// or play/pause.
void Soak::playBack() {
    SessionController* sessions = window_.sessions();
    HistoryPanel* panel = window_.historyPanel();
    if (!sessions->isOpen() || sessions->nodes().empty()) return count("playback", "no-session");
    if (inPlayback()) {
        if (chance(0.5)) {
            const int max = panel->horizonSlider()->maximum();
            panel->horizonSlider()->setValue(pick(max + 1));
            return count("playback", "seek");
        }
        if (sessions->isPlaying()) {
            sessions->setPlaying(false);
            return count("playback", "pause");
        }
        sessions->setFactor(chance(0.8) ? uniform(1.0, 100.0) : -uniform(1.0, 100.0));
        sessions->setPlaying(true);
        return count("playback", "play");
    }
    QTreeWidget* tree = panel->tree();
    std::vector<QTreeWidgetItem*> items;
    for (QTreeWidgetItemIterator it(tree); *it; ++it) items.push_back(*it);
    if (items.empty()) return count("playback", "no-node");
    QTreeWidgetItem* item = any(items);
    tree->clearSelection();
    item->setSelected(true);  // itemSelectionChanged: the panel selects the node
    count("playback", "select");
}

// The history panel's "Branch here" (a child of the played node at the playback time).
void Soak::branch() {
    if (!inPlayback()) return playBack();
    QPushButton* button = window_.historyPanel()->branchButton();
    if (!button->isEnabled()) return count("branch", "disabled");
    button->click();
    count("branch");
}

}  // namespace leme::soak
