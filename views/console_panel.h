#pragma once
// The textual steering interface: journal commands typed on a line, with field-path completion and
// a history; every answer of the kernel (applied, or refused and why) is printed below.

#include <QWidget>

#include "kernel/steering_command.h"
#include "views/command_sender.h"

class QCompleter;
class QPlainTextEdit;
class QStringListModel;

namespace leme::views {

class HistoryLineEdit;

class ConsolePanel : public QWidget {
    Q_OBJECT
  public:
    explicit ConsolePanel(QWidget* parent = nullptr);

    // Null `sender` detaches (no scenario open).
    void setSender(CommandSender* sender);
    void setCompletions(const QStringList& fieldPaths, const QStringList& entryPointPaths);
    // Runs one line as if typed.
    void execute(const QString& line);
    void print(const QString& text);

    HistoryLineEdit* input() const { return input_; }
    QPlainTextEdit* output() const { return output_; }
    QCompleter* completer() const { return completer_; }

  Q_SIGNALS:
    void steeringAnswered(const leme::SteeringCommand& command, bool ok, const QString& message);

  private:
    CommandSender* sender_ = nullptr;
    int generation_ = 0;  // answers for a closed scenario are dropped
    QPlainTextEdit* output_;
    HistoryLineEdit* input_;
    QCompleter* completer_;
    QStringListModel* completions_;
};

}  // namespace leme::views
