#pragma once
// Python syntax colours for the script dock: keywords, strings, numbers, comments.

#include <QRegularExpression>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>
#include <vector>

namespace leme::gui::scripts {

class PythonHighlighter : public QSyntaxHighlighter {
    Q_OBJECT
  public:
    explicit PythonHighlighter(QTextDocument* document);

  protected:
    void highlightBlock(const QString& text) override;

  private:
    struct Rule {
        QRegularExpression pattern;
        QTextCharFormat format;
    };
    std::vector<Rule> rules_;
};

}  // namespace leme::gui::scripts
