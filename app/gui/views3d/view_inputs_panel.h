#pragma once
// The View inputs panel: which field feeds each input of the 3D views (view_inputs.h), and for
// an input that found none, why. A scenario whose body has other names sees here what to write
// under [views] in its workbench.ini, instead of an empty view without a word.

#include <QWidget>

class QTableWidget;

namespace leme::gui::views3d {

class ViewInputs;

class ViewInputsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ViewInputsPanel(QWidget* parent = nullptr);
    void show(const ViewInputs& inputs);
    QTableWidget* table() const { return table_; }
    int unresolved() const { return unresolved_; }

  private:
    QTableWidget* table_;
    int unresolved_ = 0;
};

}  // namespace leme::gui::views3d
