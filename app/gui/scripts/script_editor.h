#pragma once
// A code editor for the script dock: line numbers in a margin, the current line shaded, and an
// error marked at its line (thesis 6.10: fix the script in the state the error appeared in).

#include <QPlainTextEdit>

namespace leme::gui::scripts {

class ScriptEditor : public QPlainTextEdit {
    Q_OBJECT
  public:
    explicit ScriptEditor(QWidget* parent = nullptr);

    // Marks `line` (1-based; 0 clears) with `message` as its tooltip.
    void markError(int line, const QString& message);
    int errorLine() const { return errorLine_; }
    int marginWidth() const;
    void paintMargin(QPaintEvent* event);

  protected:
    void resizeEvent(QResizeEvent* event) override;
    bool event(QEvent* event) override;

  private:
    void updateSelections();
    QWidget* margin_;
    int errorLine_ = 0;
    QString errorMessage_;
};

}  // namespace leme::gui::scripts
