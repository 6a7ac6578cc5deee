#include "app/gui/binding/linkage_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>
#include <initializer_list>
#include <limits>

#include "kernel/field.h"
#include "kernel/model.h"
#include "kernel/simulator.h"
#include "widgets/widget_factory.h"

namespace leme::gui::binding {

namespace {
QDoubleSpinBox* numberBox(double value, QWidget* parent) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
    box->setDecimals(6);
    box->setValue(value);
    return box;
}
}  // namespace

LinkageDialog::LinkageDialog(const Simulator& simulator, const widgets::WidgetFactory& factory,
                             QWidget* parent)
    : QDialog(parent), simulator_(simulator), factory_(factory) {
    setWindowTitle(tr("Bind widget"));
    QString lastModel;
    for (const Field* f : simulator.fields()) {
        const QString path = QString::fromStdString(f->path());
        const QString model = path.left(path.lastIndexOf(QLatin1Char('.')));
        if (model != lastModel) {
            lastModel = model;
            const Model* m = simulator.findModel(model.toStdString());
            if (m && !typesForModel(factory, *m).isEmpty()) paths_ << model;
        }
        paths_ << path;
    }

    search_ = new QLineEdit(this);
    search_->setPlaceholderText(tr("Search fields"));
    search_->setClearButtonEnabled(true);
    widgetFilter_ = new QComboBox(this);
    widgetFilter_->addItem(tr("Fields for any widget"), QString());
    for (const QString& name : factory.typeNames()) {
        widgetFilter_->addItem(tr("Fields a %1 can steer").arg(name), name);
    }
    fields_ = new QListWidget(this);
    fieldInfo_ = new QLabel(this);
    fieldInfo_->setWordWrap(true);
    types_ = new QComboBox(this);
    set_ = new QRadioButton(tr("Set"), this);
    force_ = new QRadioButton(tr("Force"), this);
    set_->setChecked(true);

    adapter_ = new QGroupBox(tr("Through a steering adapter"), this);
    adapter_->setCheckable(true);
    adapter_->setChecked(false);
    scale_ = numberBox(1.0, adapter_);
    bias_ = numberBox(0.0, adapter_);
    useMin_ = new QCheckBox(tr("Minimum"), adapter_);
    min_ = numberBox(0.0, adapter_);
    useMax_ = new QCheckBox(tr("Maximum"), adapter_);
    max_ = numberBox(0.0, adapter_);
    threshold_ = numberBox(0.0, adapter_);
    threshold_->setMinimum(0.0);
    trigger_ = new QComboBox(adapter_);
    trigger_->addItem(tr("(none)"), QString());
    std::function<void(const Model&)> collect = [&](const Model& model) {
        for (const auto& e : model.entryPoints()) {
            const QString path = QString::fromStdString(e->path);
            trigger_->addItem(path, path);
        }
        for (const auto& child : model.children()) collect(*child);
    };
    for (const auto& model : simulator.models()) collect(*model);

    auto* adapterForm = new QFormLayout(adapter_);
    adapterForm->addRow(tr("Scale"), scale_);
    adapterForm->addRow(tr("Bias"), bias_);
    adapterForm->addRow(useMin_, min_);
    adapterForm->addRow(useMax_, max_);
    adapterForm->addRow(tr("Threshold"), threshold_);
    adapterForm->addRow(tr("Trigger"), trigger_);

    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* mode = new QHBoxLayout;
    mode->addWidget(set_);
    mode->addWidget(force_);
    mode->addStretch();
    auto* form = new QFormLayout;
    form->addRow(tr("Widget"), types_);
    form->addRow(tr("Command"), mode);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Field"), this));
    auto* filters = new QHBoxLayout;
    filters->addWidget(search_, 1);
    filters->addWidget(widgetFilter_);
    layout->addLayout(filters);
    layout->addWidget(fields_, 1);
    layout->addWidget(fieldInfo_);
    layout->addLayout(form);
    layout->addWidget(adapter_);
    layout->addWidget(buttons_);

    connect(search_, &QLineEdit::textChanged, this, &LinkageDialog::refilter);
    connect(widgetFilter_, &QComboBox::currentIndexChanged, this, &LinkageDialog::refilter);
    connect(fields_, &QListWidget::currentTextChanged, this, &LinkageDialog::onFieldChanged);
    refilter();
    resize(520, 640);
}

void LinkageDialog::setFilter(const QString& text) { search_->setText(text); }

void LinkageDialog::setWidgetFilter(const QString& widgetType) {
    widgetFilter_->setCurrentIndex(std::max(0, widgetFilter_->findData(widgetType)));
}

void LinkageDialog::selectField(const QString& path) {
    if (!fields_->findItems(path, Qt::MatchExactly).isEmpty()) {
        fields_->setCurrentItem(fields_->findItems(path, Qt::MatchExactly).front());
        return;
    }
    search_->clear();
    const auto items = fields_->findItems(path, Qt::MatchExactly);
    if (!items.isEmpty()) fields_->setCurrentItem(items.front());
}

void LinkageDialog::refilter() {
    const QString current = fields_->currentItem() ? fields_->currentItem()->text() : QString();
    const QStringList words = search_->text().split(QLatin1Char(' '), Qt::SkipEmptyParts);
    const QString widget = widgetFilter_->currentData().toString();
    fields_->clear();
    for (const QString& path : paths_) {
        const bool all = std::all_of(words.begin(), words.end(), [&](const QString& w) {
            return path.contains(w, Qt::CaseInsensitive);
        });
        if (!all) continue;
        if (!widget.isEmpty()) {
            const Field* field = simulator_.findField(path.toStdString());
            const Model* model = field ? nullptr : simulator_.findModel(path.toStdString());
            const bool fits = field ? factory_.isCompatible(widget, describeField(*field))
                                    : model && typesForModel(factory_, *model).contains(widget);
            if (!fits) continue;
        }
        fields_->addItem(path);
    }
    const auto items = fields_->findItems(current, Qt::MatchExactly);
    if (!items.isEmpty()) fields_->setCurrentItem(items.front());
    onFieldChanged();
}

const Model* LinkageDialog::selectedModel() const {
    if (!fields_->currentItem()) return nullptr;
    const std::string path = fields_->currentItem()->text().toStdString();
    return simulator_.findField(path) ? nullptr : simulator_.findModel(path);
}

void LinkageDialog::onFieldChanged() {
    types_->clear();
    const Field* field = fields_->currentItem()
                             ? simulator_.findField(fields_->currentItem()->text().toStdString())
                             : nullptr;
    // A model is steered whole: the adapters only fire its entry point, so their transfer
    // options do not apply.
    const Model* model = selectedModel();
    for (QWidget* option :
         std::initializer_list<QWidget*>{scale_, bias_, useMin_, min_, useMax_, max_, threshold_}) {
        option->setEnabled(!model);
    }
    if (model) {
        const QStringList compatible = typesForModel(factory_, *model);
        for (const QString& name : compatible) {
            const widgets::WidgetType* type = factory_.type(name);
            types_->addItem(type && !type->description.isEmpty()
                                ? QStringLiteral("%1 — %2").arg(name, type->description)
                                : name,
                            name);
        }
        const int chosen = types_->findData(widgetFilter_->currentData());
        if (chosen >= 0) types_->setCurrentIndex(chosen);
        const widgets::WidgetType* type = factory_.type(types_->currentData().toString());
        std::vector<const Field*> elements;
        QStringList names;
        if (type && resolveElements(*model, *type, &elements)) {
            for (const Field* f : elements) names << QString::fromStdString(f->name());
        }
        const QString trigger = type ? defaultTrigger(*model, *type) : QString();
        fieldInfo_->setText(
            trigger.isEmpty()
                ? tr("%1 (model): %2")
                      .arg(QString::fromStdString(model->path()), names.join(QStringLiteral(", ")))
                : tr("%1 (model): %2, then %3")
                      .arg(QString::fromStdString(model->path()), names.join(QStringLiteral(", ")),
                           trigger));
        if (!trigger.isEmpty()) {
            adapterForModel_ = adapterForModel_ || !adapter_->isChecked();
            adapter_->setChecked(true);
            trigger_->setCurrentIndex(std::max(0, trigger_->findData(trigger)));
        }
        buttons_->button(QDialogButtonBox::Ok)->setEnabled(!compatible.isEmpty());
        return;
    }
    if (adapterForModel_) {  // a field after a model: no adapter firing the model's trigger
        adapterForModel_ = false;
        adapter_->setChecked(false);
        trigger_->setCurrentIndex(0);
    }
    if (!field) {
        fieldInfo_->setText(tr("Choose a field to steer."));
        buttons_->button(QDialogButtonBox::Ok)->setEnabled(false);
        return;
    }
    const widgets::ValueDescription value = describeField(*field);
    const QStringList compatible = factory_.typesFor(value);
    for (const QString& name : compatible) {
        const widgets::WidgetType* type = factory_.type(name);
        types_->addItem(type && !type->description.isEmpty()
                            ? QStringLiteral("%1 — %2").arg(name, type->description)
                            : name,
                        name);
    }
    const int chosen = types_->findData(widgetFilter_->currentData());
    if (chosen >= 0) types_->setCurrentIndex(chosen);
    const QString shape = QString::fromStdString(fieldTypeName(field->type(), field->count()));
    const QString unit = field->meta().unit.empty() ? QStringLiteral("1")
                                                    : QString::fromStdString(field->meta().unit);
    if (compatible.isEmpty()) {
        fieldInfo_->setText(tr("%1 (%2, %3): no widget can steer this field.")
                                .arg(QString::fromStdString(field->path()), shape, unit));
    } else {
        fieldInfo_->setText(
            QStringLiteral("%1 (%2, %3)").arg(QString::fromStdString(field->path()), shape, unit));
    }
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(!compatible.isEmpty());
}

BindingSpec LinkageDialog::spec() const {
    BindingSpec s;
    s.fieldPath = fields_->currentItem() ? fields_->currentItem()->text() : QString();
    s.widgetType = types_->currentData().toString();
    s.force = force_->isChecked();
    s.useAdapter = adapter_->isChecked();
    s.trigger = trigger_->currentData().toString();
    if (selectedModel()) return s;  // a model binding's adapters only fire the trigger
    s.scale = scale_->value();
    s.bias = bias_->value();
    if (useMin_->isChecked()) s.min = min_->value();
    if (useMax_->isChecked()) s.max = max_->value();
    s.threshold = threshold_->value();
    return s;
}

}  // namespace leme::gui::binding
