#include "views/event_log_panel.h"

#include <QCheckBox>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QTableView>
#include <QTextStream>
#include <QVBoxLayout>

#include "views/event_log_model.h"

namespace leme::views {

EventLogPanel::EventLogPanel(QWidget* parent) : QWidget(parent) {
    model_ = new EventLogModel(50000, this);
    filter_ = new EventLogFilter(this);
    filter_->setSourceModel(model_);

    auto* controls = new QHBoxLayout;
    for (const LogLevel level :
         {LogLevel::Info, LogLevel::Warning, LogLevel::Error, LogLevel::Event, LogLevel::Debug}) {
        auto* box = new QCheckBox(EventLogModel::levelText(level), this);
        box->setChecked(true);
        connect(box, &QCheckBox::toggled, this,
                [this, level](bool on) { filter_->setLevelShown(level, on); });
        controls->addWidget(box);
    }
    text_ = new QLineEdit(this);
    text_->setPlaceholderText(tr("Filter by text"));
    text_->setClearButtonEnabled(true);
    text_->setMinimumWidth(160);
    connect(text_, &QLineEdit::textChanged, filter_, &EventLogFilter::setText);
    controls->addWidget(text_, 1);
    follow_ = new QCheckBox(tr("Follow"), this);
    follow_->setToolTip(tr("Keep the newest message in view"));
    follow_->setChecked(true);
    controls->addWidget(follow_);
    auto* clearButton = new QPushButton(tr("Clear"), this);
    connect(clearButton, &QPushButton::clicked, this, &EventLogPanel::clear);
    controls->addWidget(clearButton);
    auto* exportButton = new QPushButton(tr("Export…"), this);
    connect(exportButton, &QPushButton::clicked, this, &EventLogPanel::exportWithDialog);
    controls->addWidget(exportButton);

    view_ = new QTableView(this);
    view_->setModel(filter_);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setWordWrap(false);
    view_->verticalHeader()->hide();
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 4);
    view_->horizontalHeader()->setStretchLastSection(true);
    view_->setColumnWidth(EventLogModel::TimeColumn, 90);
    view_->setColumnWidth(EventLogModel::LevelColumn, 70);
    view_->setColumnWidth(EventLogModel::SourceColumn, 140);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(controls);
    layout->addWidget(view_);
}

void EventLogPanel::append(const std::vector<LogEntry>& entries) {
    if (entries.empty()) return;
    model_->append(entries);
    if (follow_->isChecked()) view_->scrollToBottom();
}

void EventLogPanel::clear() { model_->clear(); }

bool EventLogPanel::exportTo(const QString& fileName, QString& error) const {
    QSaveFile file(fileName);  // the previous file stays whole until the new one is complete
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        error = file.errorString();
        return false;
    }
    QTextStream out(&file);
    for (int row = 0; row < filter_->rowCount(); ++row) {
        const int sourceRow = filter_->mapToSource(filter_->index(row, 0)).row();
        out << QString::fromStdString(formatLogEntry(model_->entry(sourceRow))) << '\n';
    }
    out.flush();
    if (file.error() != QFileDevice::NoError || !file.commit()) {
        error = file.errorString();
        return false;
    }
    return true;
}

void EventLogPanel::exportWithDialog() {
    const QString fileName = QFileDialog::getSaveFileName(
        this, tr("Export log"), QStringLiteral("leme-log.txt"), tr("Text files (*.txt *.log)"));
    if (fileName.isEmpty()) return;
    QString error;
    if (!exportTo(fileName, error)) {
        QMessageBox::warning(this, tr("Export log"),
                             tr("Cannot write %1: %2").arg(fileName, error));
    }
}

}  // namespace leme::views
