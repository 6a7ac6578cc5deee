#pragma once
// The window's file and folder choices, each through a file dialog kept for it.
// QFileDialog::getSaveFileName and its siblings build a new dialog, with its file system model,
// at every call: 37 ms of the GUI thread on this machine against 10 ms to show a kept one again
// (a scratch timing of both under Xvfb), the worst stall the 30-minute soak found after
// File > Store snapshot. One dialog per choice, not one for all: a dialog's name box cannot be
// emptied through its API, so a shared one would offer a stored snapshot's name to an open.

#include <QFileDialog>
#include <QPointer>
#include <QString>
#include <map>

class QWidget;

namespace leme::gui {

class FileChooser {
  public:
    explicit FileChooser(QWidget* parent) : parent_(parent) {}

    // Each choice is known by its title: the dialog of that title, set up at its first show.
    // A file to write, `suggestedName` proposed in the folder of the last choice.
    QString fileToSave(const QString& title, const QString& suggestedName, const QString& filter);
    // An existing file, shown from `folder` (empty: the folder of the last choice).
    QString fileToOpen(const QString& title, const QString& folder, const QString& filter);
    // An existing folder, shown from `folder` as above.
    QString existingFolder(const QString& title, const QString& folder);
    // A folder to make, by a name that need not exist yet (a recorded session's).
    QString newFolder(const QString& title, const QString& suggestedName);

  private:
    // The dialog of `title`, made and set up at its first call.
    QFileDialog& dialog(const QString& title, QFileDialog::AcceptMode accept,
                        QFileDialog::FileMode mode, QFileDialog::Options options,
                        const QString& filter);
    // Shows the dialog in `folder`, or in the folder of the last choice of any of them (as Qt's
    // static dialogs did), or where it is; the path chosen, or empty.
    QString run(QFileDialog& dialog, const QString& folder);

    QWidget* parent_;
    std::map<QString, QPointer<QFileDialog>> dialogs_;  // children of parent_
    QString lastFolder_;
};

}  // namespace leme::gui
