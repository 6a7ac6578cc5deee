#include "app/gui/file_chooser.h"

#include <QFileDialog>
#include <QFileInfo>

namespace leme::gui {

QFileDialog& FileChooser::dialog(const QString& title, bool& made) {
    QPointer<QFileDialog>& kept = dialogs_[title];
    made = !kept;
    if (made) kept = new QFileDialog(parent_, title);
    return *kept;
}

QString FileChooser::run(QFileDialog& dialog, const QString& folder) {
    if (!folder.isEmpty()) {
        dialog.setDirectory(folder);
    } else if (!lastFolder_.isEmpty()) {
        dialog.setDirectory(lastFolder_);
    }
    if (dialog.exec() != QDialog::Accepted) return {};
    const QString chosen = dialog.selectedFiles().value(0);
    // A path typed whole into the name box leaves the dialog's folder as it was.
    if (!chosen.isEmpty()) lastFolder_ = QFileInfo(chosen).absolutePath();
    return chosen;
}

QString FileChooser::fileToSave(const QString& title, const QString& suggestedName,
                                const QString& filter) {
    bool made = false;
    QFileDialog& d = dialog(title, made);
    if (made) {
        d.setAcceptMode(QFileDialog::AcceptSave);
        d.setFileMode(QFileDialog::AnyFile);
        d.setNameFilter(filter);
    }
    d.selectFile(suggestedName);
    return run(d, {});
}

QString FileChooser::fileToOpen(const QString& title, const QString& folder,
                                const QString& filter) {
    bool made = false;
    QFileDialog& d = dialog(title, made);
    if (made) {
        d.setAcceptMode(QFileDialog::AcceptOpen);
        d.setFileMode(QFileDialog::ExistingFile);
        d.setNameFilter(filter);
    }
    return run(d, folder);
}

QString FileChooser::existingFolder(const QString& title, const QString& folder) {
    bool made = false;
    QFileDialog& d = dialog(title, made);
    if (made) {
        d.setAcceptMode(QFileDialog::AcceptOpen);
        d.setFileMode(QFileDialog::Directory);
        d.setOption(QFileDialog::ShowDirsOnly);
    }
    return run(d, folder);
}

QString FileChooser::newFolder(const QString& title, const QString& suggestedName) {
    bool made = false;
    QFileDialog& d = dialog(title, made);
    if (made) {
        d.setAcceptMode(QFileDialog::AcceptSave);
        d.setFileMode(QFileDialog::AnyFile);
        d.setOption(QFileDialog::ShowDirsOnly);
    }
    d.selectFile(suggestedName);
    return run(d, {});
}

}  // namespace leme::gui
