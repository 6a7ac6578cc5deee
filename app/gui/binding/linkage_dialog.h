#pragma once
// The linkage dialog (thesis Fig 5.19): pick a field (a search box filters the paths), a widget
// type that can steer it, set or force, and the options of an optional steering adapter. The
// other way round works too: choose a widget type first and the list keeps only the fields it can
// steer (type, size, unit dimension). A model that a widget steers as a whole (SCDynamics for
// OrbitalElements) is listed before its fields; chosen, the binding goes through adapters that
// fire the model's entry point (UpdateStateVector), as the thesis's orbital adapters do.

#include <QDialog>
#include <QStringList>

#include "app/gui/binding/field_binding.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QRadioButton;
class QGroupBox;

namespace leme {
class Model;
class Simulator;
}  // namespace leme

namespace leme::gui::binding {

class LinkageDialog : public QDialog {
    Q_OBJECT
  public:
    LinkageDialog(const Simulator& simulator, const widgets::WidgetFactory& factory,
                  QWidget* parent = nullptr);

    BindingSpec spec() const;
    // For the tests and for "bind this field" entry points.
    void selectField(const QString& path);
    void setFilter(const QString& text);
    // Keeps only the fields `widgetType` can steer; empty for every field.
    void setWidgetFilter(const QString& widgetType);
    QListWidget* fieldList() const { return fields_; }
    QComboBox* widgetTypes() const { return types_; }

  private:
    void refilter();
    void onFieldChanged();
    const Model* selectedModel() const;

    const Simulator& simulator_;
    const widgets::WidgetFactory& factory_;
    QStringList paths_;  // fields, and before its fields each model a widget steers whole
    QLineEdit* search_;
    QComboBox* widgetFilter_;
    QListWidget* fields_;
    QLabel* fieldInfo_;
    QComboBox* types_;
    QRadioButton* set_;
    QRadioButton* force_;
    QGroupBox* adapter_;
    QDoubleSpinBox* scale_;
    QDoubleSpinBox* bias_;
    QCheckBox* useMin_;
    QDoubleSpinBox* min_;
    QCheckBox* useMax_;
    QDoubleSpinBox* max_;
    QDoubleSpinBox* threshold_;
    QComboBox* trigger_;
    QDialogButtonBox* buttons_;
    bool adapterForModel_ = false;  // the adapter was turned on for a model, not by the user
};

}  // namespace leme::gui::binding
