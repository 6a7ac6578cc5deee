#include "app/gui/breakpoints/breakpoints_feature.h"

#include <QAction>
#include <QInputDialog>
#include <QLineEdit>
#include <QMainWindow>

#include "app/gui/breakpoints/breakpoints_dialog.h"

namespace leme::gui::breakpoints {

BreakpointsFeature::BreakpointsFeature(const WorkbenchContext& context)
    : WorkbenchFeature(context) {
    dialog_ = new BreakpointsDialog(poster(), window());
    show_ = new QAction(tr("&Breakpoints…"), this);
    show_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_B));
    connect(show_, &QAction::triggered, this, [this] {
        dialog_->refresh();
        dialog_->show();
        dialog_->raise();
    });
    connect(bus(), &WorkbenchBus::breakpointRequested, this, &BreakpointsFeature::ask);
}

void BreakpointsFeature::opened() { dialog_->refresh(); }

void BreakpointsFeature::closing() { dialog_->clear(); }

void BreakpointsFeature::breakpointHit(const QString& message) {
    dialog_->showHit(message);
    dialog_->refresh();
}

void BreakpointsFeature::ask(const QString& path, const QString& value) {
    bool ok = false;
    const bool numeric = !value.isEmpty() && !value.startsWith(QLatin1Char('[')) &&
                         !value.startsWith(QLatin1Char('"'));
    const QString suggestion = numeric ? QStringLiteral("%1 > %2").arg(path, value)
                                       : QStringLiteral("%1 changes").arg(path);
    const QString rule = QInputDialog::getText(
        window(), tr("Breakpoint on %1").arg(path),
        tr("Rule (PATH OP VALUE with OP one of < <= > >= == != crosses, or PATH changes; "
           "';' between rules):"),
        QLineEdit::Normal, suggestion, &ok);
    if (!ok || rule.trimmed().isEmpty()) return;
    QString name = path.section(QLatin1Char('.'), -1);
    for (int n = 2; dialog_->rowOf(name) >= 0; ++n) {
        name = path.section(QLatin1Char('.'), -1) + QString::number(n);
    }
    dialog_->addBreakpoint(name, rule.trimmed(), true);
    dialog_->show();
    dialog_->raise();
}

}  // namespace leme::gui::breakpoints
