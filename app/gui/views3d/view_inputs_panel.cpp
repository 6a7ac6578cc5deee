#include "app/gui/views3d/view_inputs_panel.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/gui/views3d/view_inputs.h"

namespace leme::gui::views3d {

ViewInputsPanel::ViewInputsPanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("ViewInputsPanel"));
    table_ = new QTableWidget(0, 4, this);
    table_->setHorizontalHeaderLabels({tr("Input"), tr("What"), tr("Field"), tr("Status")});
    table_->horizontalHeader()->setSectionResizeMode(3, QHeaderView::Stretch);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    auto* hint = new QLabel(
        tr("A scenario names these fields in its workbench.ini, section [views] (key = input)."),
        this);
    hint->setWordWrap(true);
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(2, 2, 2, 2);
    box->addWidget(table_);
    box->addWidget(hint);
}

void ViewInputsPanel::show(const ViewInputs& inputs) {
    table_->setRowCount(int(inputs.inputs().size()));
    unresolved_ = 0;
    for (int row = 0; row < table_->rowCount(); ++row) {
        const ViewInput& input = inputs.inputs()[std::size_t(row)];
        table_->setItem(row, 0, new QTableWidgetItem(input.role));
        table_->setItem(row, 1, new QTableWidgetItem(input.description));
        table_->setItem(row, 2, new QTableWidgetItem(input.path));
        auto* status = new QTableWidgetItem(input.problem.isEmpty() ? tr("fed") : input.problem);
        if (!input.problem.isEmpty()) {
            status->setForeground(QColor(180, 40, 30));
            ++unresolved_;
        }
        table_->setItem(row, 3, status);
    }
    table_->resizeColumnsToContents();
}

}  // namespace leme::gui::views3d
