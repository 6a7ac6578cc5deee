#pragma once
// The breakpoints dialog (thesis 6.12, Fig 6.55): the kernel's breakpoints with their rules, any
// or all of them, enabled or not; add, enable, disable and remove go to the BreakpointSet as tasks
// posted to the simulation thread. A hit holds the run (the kernel does it) and the dialog
// highlights the breakpoint that fired.

#include <QDialog>
#include <functional>

#include "kernel/result.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace leme {
class Simulator;
}

namespace leme::gui::breakpoints {

class BreakpointsDialog : public QDialog {
    Q_OBJECT
  public:
    using Task = std::function<Result(Simulator&)>;
    using Answer = std::function<void(const Result&)>;
    // Posts a task to the simulation thread; the answer comes on the GUI thread.
    using Poster = std::function<void(Task, Answer)>;

    explicit BreakpointsDialog(Poster poster, QWidget* parent = nullptr);

    // Adds (or replaces) breakpoint `name`: rules separated by ';', all of them or any.
    void addBreakpoint(const QString& name, const QString& rules, bool requireAll);
    void removeBreakpoint(const QString& name);
    void setBreakpointEnabled(const QString& name, bool enabled);
    // Reads the kernel's breakpoints again.
    void refresh();
    // A breakpoint fired; `message` is the kernel's log text ("name: rule at t=… s").
    void showHit(const QString& message);
    // No scenario, or a new one.
    void clear();

    QTableWidget* table() const { return table_; }
    QString highlighted() const { return highlighted_; }
    int rowOf(const QString& name) const;

  Q_SIGNALS:
    void changed();

  private:
    void post(Task task, const QString& done);
    void applyHighlight();

    Poster poster_;
    QTableWidget* table_;
    QLineEdit* name_;
    QLineEdit* rules_;
    QCheckBox* requireAll_;
    QLabel* message_;
    QString highlighted_;
    bool filling_ = false;
};

}  // namespace leme::gui::breakpoints
