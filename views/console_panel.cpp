#include "views/console_panel.h"

#include <QCompleter>
#include <QFontDatabase>
#include <QPlainTextEdit>
#include <QPointer>
#include <QStringListModel>
#include <QVBoxLayout>

#include "views/console_command.h"
#include "views/history_line_edit.h"

namespace leme::views {

ConsolePanel::ConsolePanel(QWidget* parent) : QWidget(parent) {
    const QFont fixed = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    output_ = new QPlainTextEdit(this);
    output_->setReadOnly(true);
    output_->setFont(fixed);
    output_->setMaximumBlockCount(5000);
    input_ = new HistoryLineEdit(this);
    input_->setFont(fixed);
    input_->setPlaceholderText(tr("set|force|unforce|trigger|link|unlink|reschedule …   (help)"));
    completions_ = new QStringListModel(this);
    completer_ = new QCompleter(completions_, this);
    completer_->setCaseSensitivity(Qt::CaseInsensitive);
    completer_->setModelSorting(QCompleter::CaseInsensitivelySortedModel);
    completer_->setMaxVisibleItems(12);
    input_->setCompleter(completer_);
    connect(input_, &QLineEdit::returnPressed, this, [this] {
        const QString line = input_->text();
        input_->remember(line);
        input_->clear();
        execute(line);
    });

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(output_);
    layout->addWidget(input_);
}

void ConsolePanel::setSender(CommandSender* sender) {
    sender_ = sender;
    ++generation_;
}

void ConsolePanel::setCompletions(const QStringList& fieldPaths,
                                  const QStringList& entryPointPaths) {
    // Whole commands, so typing "force Ecl" offers "force Eclipse.Eclipse_Y_Status".
    QStringList lines;
    for (const QString& path : fieldPaths) {
        lines << QStringLiteral("set ") + path << QStringLiteral("force ") + path
              << QStringLiteral("unforce ") + path;
    }
    for (const QString& path : entryPointPaths) lines << QStringLiteral("trigger ") + path;
    lines.sort(Qt::CaseInsensitive);
    // The same scenario opened again (a branch reopens it) keeps its list: a new one resets the
    // completer's model, a few ms of the load.
    if (lines != completions_->stringList()) completions_->setStringList(lines);
}

void ConsolePanel::print(const QString& text) { output_->appendPlainText(text); }

void ConsolePanel::execute(const QString& line) {
    const QString trimmed = line.trimmed();
    if (trimmed.isEmpty()) return;
    print(QStringLiteral("> ") + trimmed);
    if (trimmed == QLatin1String("help")) {
        print(
            tr("Commands, as in a steering journal without the time column:\n"
               "  set PATH VALUE      change a value (PATH[i] for one element)\n"
               "  force PATH VALUE    hold a value until unforced\n"
               "  unforce PATH        give the field back to its model\n"
               "  trigger PATH        run an entry point once\n"
               "  link FROM -> TO     wire an output to an input (X[i] for one element)\n"
               "  unlink TO           remove the links into an input\n"
               "  reschedule TASK PERIOD [OFFSET]   run a task every PERIOD seconds\n"
               "  clear               empty this console\n"
               "Values: true/false, numbers, [a,b,c], enum names."));
        return;
    }
    if (trimmed == QLatin1String("clear")) {
        output_->clear();
        return;
    }
    const ConsoleParse parsed = parseConsoleCommand(trimmed.toStdString());
    if (!parsed.command) {
        print(tr("error: %1").arg(QString::fromStdString(parsed.error)));
        return;
    }
    if (!sender_) {
        print(tr("error: no scenario is open"));
        return;
    }
    const SteeringCommand command = *parsed.command;
    QPointer<ConsolePanel> self(this);
    const int generation = generation_;
    sender_->send(command, [self, generation, command](const Result& result) {
        if (!self || self->generation_ != generation) return;
        const QString message = QString::fromStdString(result.message);
        if (result.ok) {
            self->print(message.isEmpty() ? ConsolePanel::tr("ok")
                                          : ConsolePanel::tr("ok: %1").arg(message));
        } else {
            self->print(ConsolePanel::tr("refused: %1").arg(message));
        }
        Q_EMIT self->steeringAnswered(command, result.ok, message);
    });
}

}  // namespace leme::views
