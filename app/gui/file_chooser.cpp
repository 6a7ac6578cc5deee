#include "app/gui/file_chooser.h"

#include <QFileDialog>
#include <QFileInfo>

namespace leme::gui {

QFileDialog& FileChooser::dialog(const QString& title, QFileDialog::AcceptMode accept,
                                 QFileDialog::FileMode mode, QFileDialog::Options options,
                                 const QString& filter) {
    QPointer<QFileDialog>& kept = dialogs_[title];
    if (!kept) {
        kept = new QFileDialog(parent_, title);
        kept->setAcceptMode(accept);
        kept->setFileMode(mode);
        kept->setOptions(options);
        if (!filter.isEmpty()) kept->setNameFilter(filter);
    }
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
    QFileDialog& d = dialog(title, QFileDialog::AcceptSave, QFileDialog::AnyFile, {}, filter);
    d.selectFile(suggestedName);
    return run(d, {});
}

QString FileChooser::fileToOpen(const QString& title, const QString& folder,
                                const QString& filter) {
    return run(dialog(title, QFileDialog::AcceptOpen, QFileDialog::ExistingFile, {}, filter),
               folder);
}

QString FileChooser::existingFolder(const QString& title, const QString& folder) {
    return run(dialog(title, QFileDialog::AcceptOpen, QFileDialog::Directory,
                      QFileDialog::ShowDirsOnly, {}),
               folder);
}

QString FileChooser::newFolder(const QString& title, const QString& suggestedName) {
    QFileDialog& d =
        dialog(title, QFileDialog::AcceptSave, QFileDialog::AnyFile, QFileDialog::ShowDirsOnly, {});
    d.selectFile(suggestedName);
    return run(d, {});
}

}  // namespace leme::gui
