#pragma once
// The script dock's panel (issue 16): the scenario's Python models, the chosen one's script in
// an editor, Save (which reloads it into the running simulation) and Reload, and the answer.

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace leme::gui::scripts {

class ScriptEditor;

class ScriptsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ScriptsPanel(QWidget* parent = nullptr);

    // The script models: instance names and their files.
    void setScripts(const QStringList& instances, const QStringList& files);
    QString instance() const;
    QString file() const;
    ScriptEditor* editor() const { return editor_; }
    // Writes the editor's text to the file; false with the reason in the status line, or when
    // the file could not be opened for editing.
    bool save();
    // The kernel's answer to a reload: an error is marked at its line of this file.
    void showAnswer(bool ok, const QString& message);

  Q_SIGNALS:
    void reloadRequested(const QString& instance);

  private:
    void openChosen();
    void showUnreadable(const QString& message);
    void setEditable(bool editable);
    QComboBox* chooser_;
    ScriptEditor* editor_;
    QPushButton* save_;
    QPushButton* reload_;
    QLabel* status_;
    QStringList files_;
    bool editable_ = false;  // the editor holds the chosen file's text, for Save to write
};

}  // namespace leme::gui::scripts
