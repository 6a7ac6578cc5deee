#include "app/gui/scripts/scripts_panel.h"

#include <QComboBox>
#include <QFile>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QShortcut>
#include <QStringDecoder>
#include <QVBoxLayout>

#include "app/gui/scripts/python_highlighter.h"
#include "app/gui/scripts/script_editor.h"

namespace leme::gui::scripts {

ScriptsPanel::ScriptsPanel(QWidget* parent)
    : QWidget(parent),
      chooser_(new QComboBox(this)),
      editor_(new ScriptEditor(this)),
      save_(new QPushButton(tr("Save and reload"), this)),
      reload_(new QPushButton(tr("Reload"), this)),
      status_(new QLabel(this)) {
    new PythonHighlighter(editor_->document());
    auto* bar = new QHBoxLayout;
    bar->addWidget(chooser_, 1);
    bar->addWidget(save_);
    bar->addWidget(reload_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(bar);
    layout->addWidget(editor_, 1);
    layout->addWidget(status_);
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    save_->setToolTip(tr("Write the file; the simulation takes the new code between two instants"));
    reload_->setToolTip(tr("Load the file again as it is on disk (journaled: reload INSTANCE)"));
    connect(chooser_, &QComboBox::currentIndexChanged, this, [this] { openChosen(); });
    connect(save_, &QPushButton::clicked, this, [this] {
        if (save()) Q_EMIT reloadRequested(instance());
    });
    connect(reload_, &QPushButton::clicked, this, [this] { Q_EMIT reloadRequested(instance()); });
    auto* shortcut = new QShortcut(QKeySequence::Save, editor_);
    shortcut->setContext(Qt::WidgetShortcut);
    connect(shortcut, &QShortcut::activated, save_, &QPushButton::click);
    setScripts({}, {});
}

void ScriptsPanel::setScripts(const QStringList& instances, const QStringList& files) {
    files_ = files;
    chooser_->blockSignals(true);
    chooser_->clear();
    chooser_->addItems(instances);
    chooser_->blockSignals(false);
    const bool any = !instances.isEmpty();
    setEditable(any);
    reload_->setEnabled(any);
    if (!any) {
        editor_->setPlainText(QString());
        status_->setText(tr("This scenario has no Python model (docs/python.md)."));
        return;
    }
    openChosen();
}

QString ScriptsPanel::instance() const { return chooser_->currentText(); }

QString ScriptsPanel::file() const {
    const int i = chooser_->currentIndex();
    return i >= 0 && i < files_.size() ? files_[i] : QString();
}

void ScriptsPanel::openChosen() {
    QFile in(file());
    if (!in.open(QIODevice::ReadOnly)) {
        showUnreadable(tr("Cannot read %1").arg(file()));
        return;
    }
    // Python source is UTF-8 text: anything else would come back from Save with its bytes
    // replaced, so it is not opened for editing.
    const QByteArray bytes = in.readAll();
    QStringDecoder utf8(QStringDecoder::Utf8);
    const QString text = utf8(bytes);
    if (utf8.hasError() || bytes.contains('\0')) {
        showUnreadable(tr("Cannot edit %1: it is not UTF-8 text").arg(file()));
        return;
    }
    editor_->setPlainText(text);
    editor_->document()->setModified(false);
    editor_->markError(0, QString());
    setEditable(true);
    status_->setText(file());
}

void ScriptsPanel::showUnreadable(const QString& message) {
    // The editor would still hold the previous script, which Save would write over this file.
    editor_->setPlainText(QString());
    editor_->markError(0, QString());
    setEditable(false);
    status_->setText(message);
}

void ScriptsPanel::setEditable(bool editable) {
    editable_ = editable;
    editor_->setEnabled(editable);
    save_->setEnabled(editable);
}

bool ScriptsPanel::save() {
    if (!editable_) return false;  // the editor holds nothing of this file
    // Written beside and renamed over: a crash while saving keeps the previous script whole.
    QSaveFile out(file());
    if (!out.open(QIODevice::WriteOnly) || out.write(editor_->toPlainText().toUtf8()) < 0 ||
        !out.commit()) {
        status_->setText(tr("Cannot write %1").arg(file()));
        return false;
    }
    editor_->document()->setModified(false);
    return true;
}

void ScriptsPanel::showAnswer(bool ok, const QString& message) {
    if (ok) {
        editor_->markError(0, QString());
        status_->setText(tr("%1 reloaded").arg(instance()));
        return;
    }
    // "FILE:LINE: Type: message": the line of this script, when the error is in it.
    const QRegularExpression at(QRegularExpression::escape(file()) + QStringLiteral(":(\\d+):"));
    const auto match = at.match(message);
    editor_->markError(match.hasMatch() ? match.captured(1).toInt() : 0, message);
    status_->setText(message.section(QLatin1Char('\n'), 0, 0));
}

}  // namespace leme::gui::scripts
