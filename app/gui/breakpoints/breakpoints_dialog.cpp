#include "app/gui/breakpoints/breakpoints_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <memory>
#include <vector>

#include "kernel/breakpoint.h"
#include "kernel/simulator.h"

namespace leme::gui::breakpoints {

namespace {
enum Column { kName, kRules, kMode, kEnabled, kColumns };

struct BreakpointRow {
    QString name;
    QString rules;
    bool requireAll = false;
    bool enabled = true;
};
}  // namespace

BreakpointsDialog::BreakpointsDialog(Poster poster, QWidget* parent)
    : QDialog(parent), poster_(std::move(poster)) {
    setObjectName(QStringLiteral("BreakpointsDialog"));
    setWindowTitle(tr("Breakpoints"));
    table_ = new QTableWidget(0, kColumns, this);
    table_->setHorizontalHeaderLabels({tr("Name"), tr("Rules"), tr("Mode"), tr("Enabled")});
    table_->horizontalHeader()->setSectionResizeMode(kRules, QHeaderView::Stretch);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (filling_ || item->column() != kEnabled) return;
        const QTableWidgetItem* name = table_->item(item->row(), kName);
        if (name) setBreakpointEnabled(name->text(), item->checkState() == Qt::Checked);
    });

    name_ = new QLineEdit(this);
    name_->setPlaceholderText(tr("e.g. high-rate"));
    rules_ = new QLineEdit(this);
    rules_->setPlaceholderText(tr("PATH OP VALUE; PATH changes; ENTRYPOINT runs"));
    requireAll_ = new QCheckBox(tr("All rules at once"), this);
    auto* add = new QPushButton(tr("&Add"), this);
    connect(add, &QPushButton::clicked, this, [this] {
        QString name = name_->text().trimmed();
        if (name.isEmpty()) name = tr("Breakpoint %1").arg(table_->rowCount() + 1);
        addBreakpoint(name, rules_->text(), requireAll_->isChecked());
    });
    connect(rules_, &QLineEdit::returnPressed, add, &QPushButton::click);
    auto* remove = new QPushButton(tr("Re&move"), this);
    connect(remove, &QPushButton::clicked, this, [this] {
        const int row = table_->currentRow();
        if (row >= 0 && table_->item(row, kName))
            removeBreakpoint(table_->item(row, kName)->text());
    });
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("BreakpointsMessage"));
    message_->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(tr("Name:"), name_);
    form->addRow(tr("Rules:"), rules_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(requireAll_);
    buttons->addStretch();
    buttons->addWidget(add);
    buttons->addWidget(remove);
    auto* closeBox = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(closeBox, &QDialogButtonBox::rejected, this, &QDialog::hide);
    auto* box = new QVBoxLayout(this);
    box->addWidget(table_);
    box->addLayout(form);
    box->addLayout(buttons);
    box->addWidget(message_);
    box->addWidget(closeBox);
    resize(640, 360);
}

void BreakpointsDialog::post(Task task, const QString& done) {
    if (!poster_) return;
    QPointer<BreakpointsDialog> self(this);
    poster_(std::move(task), [self, done](const Result& result) {
        if (!self) return;
        self->message_->setText(result.ok ? done : QString::fromStdString(result.message));
        self->refresh();
    });
}

void BreakpointsDialog::addBreakpoint(const QString& name, const QString& rules, bool requireAll) {
    Breakpoint breakpoint;
    breakpoint.name = name.toStdString();
    breakpoint.requireAll = requireAll;
    for (const QString& text : rules.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        if (text.trimmed().isEmpty()) continue;
        BreakRule rule;
        std::string error;
        if (!parseBreakRule(text.trimmed().toStdString(), rule, error)) {
            message_->setText(tr("Rule refused: %1").arg(QString::fromStdString(error)));
            return;
        }
        breakpoint.rules.push_back(std::move(rule));
    }
    if (breakpoint.rules.empty()) {
        message_->setText(tr("A breakpoint needs at least one rule."));
        return;
    }
    post([breakpoint](Simulator& sim) { return sim.breakpoints().add(breakpoint, sim); },
         tr("Breakpoint %1 added").arg(name));
}

void BreakpointsDialog::removeBreakpoint(const QString& name) {
    const std::string key = name.toStdString();
    post([key](Simulator& sim) { return sim.breakpoints().remove(key); },
         tr("Breakpoint %1 removed").arg(name));
}

void BreakpointsDialog::setBreakpointEnabled(const QString& name, bool enabled) {
    const std::string key = name.toStdString();
    post([key, enabled](Simulator& sim) { return sim.breakpoints().setEnabled(key, enabled); },
         enabled ? tr("Breakpoint %1 enabled").arg(name) : tr("Breakpoint %1 disabled").arg(name));
}

void BreakpointsDialog::refresh() {
    if (!poster_) return;
    auto rows = std::make_shared<std::vector<BreakpointRow>>();
    QPointer<BreakpointsDialog> self(this);
    poster_(
        [rows](Simulator& sim) {
            for (const Breakpoint& b : sim.breakpoints().all()) {
                QStringList texts;
                for (const BreakRule& r : b.rules) texts << QString::fromStdString(r.text);
                rows->push_back({QString::fromStdString(b.name), texts.join(QStringLiteral("; ")),
                                 b.requireAll, b.enabled});
            }
            return Result::success();
        },
        [self, rows](const Result& result) {
            if (!self || !result.ok) return;
            self->filling_ = true;
            self->table_->setRowCount(int(rows->size()));
            for (int i = 0; i < int(rows->size()); ++i) {
                const BreakpointRow& row = (*rows)[std::size_t(i)];
                self->table_->setItem(i, kName, new QTableWidgetItem(row.name));
                self->table_->setItem(i, kRules, new QTableWidgetItem(row.rules));
                self->table_->setItem(i, kMode,
                                      new QTableWidgetItem(row.requireAll ? tr("all") : tr("any")));
                auto* enabled = new QTableWidgetItem;
                enabled->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
                enabled->setCheckState(row.enabled ? Qt::Checked : Qt::Unchecked);
                self->table_->setItem(i, kEnabled, enabled);
            }
            self->applyHighlight();
            self->filling_ = false;
            Q_EMIT self->changed();
        });
}

int BreakpointsDialog::rowOf(const QString& name) const {
    for (int i = 0; i < table_->rowCount(); ++i) {
        if (table_->item(i, kName) && table_->item(i, kName)->text() == name) return i;
    }
    return -1;
}

void BreakpointsDialog::showHit(const QString& message) {
    const qsizetype colon = message.indexOf(QStringLiteral(": "));
    highlighted_ = colon < 0 ? message : message.left(colon);
    message_->setText(tr("Hit: %1").arg(message));
    applyHighlight();
}

void BreakpointsDialog::applyHighlight() {
    const bool wasFilling = filling_;
    filling_ = true;
    const QColor hit(255, 200, 120);
    for (int i = 0; i < table_->rowCount(); ++i) {
        const bool on = table_->item(i, kName) && table_->item(i, kName)->text() == highlighted_;
        for (int c = 0; c < kColumns; ++c) {
            if (QTableWidgetItem* item = table_->item(i, c)) {
                item->setBackground(on ? QBrush(hit) : QBrush());
            }
        }
        if (on) table_->selectRow(i);
    }
    filling_ = wasFilling;
}

void BreakpointsDialog::clear() {
    filling_ = true;
    table_->setRowCount(0);
    filling_ = false;
    highlighted_.clear();
    message_->clear();
}

}  // namespace leme::gui::breakpoints
