#include "app/gui/scripts/python_highlighter.h"

namespace leme::gui::scripts {

PythonHighlighter::PythonHighlighter(QTextDocument* document) : QSyntaxHighlighter(document) {
    auto format = [](const QColor& colour, bool bold = false) {
        QTextCharFormat f;
        f.setForeground(colour);
        if (bold) f.setFontWeight(QFont::Bold);
        return f;
    };
    const QStringList keywords = {
        "and",    "as",     "assert", "break",   "class",    "continue", "def",    "del",  "elif",
        "else",   "except", "False",  "finally", "for",      "from",     "global", "if",   "import",
        "in",     "is",     "lambda", "None",    "nonlocal", "not",      "or",     "pass", "raise",
        "return", "True",   "try",    "while",   "with",     "yield"};
    for (const QString& word : keywords) {
        rules_.push_back({QRegularExpression(QStringLiteral("\\b%1\\b").arg(word)),
                          format(QColor(0x1f, 0x4e, 0xb4), true)});
    }
    rules_.push_back(
        {QRegularExpression(QStringLiteral("\\b[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?\\b")),
         format(QColor(0x0b, 0x7a, 0x6f))});
    rules_.push_back({QRegularExpression(QStringLiteral(
                          "\"[^\"\\\\]*(\\\\.[^\"\\\\]*)*\"|'[^'\\\\]*(\\\\.[^'\\\\]*)*'")),
                      format(QColor(0xa3, 0x15, 0x15))});
    rules_.push_back(
        {QRegularExpression(QStringLiteral("#[^\n]*")), format(QColor(0x6a, 0x73, 0x7d))});
}

void PythonHighlighter::highlightBlock(const QString& text) {
    for (const Rule& rule : rules_) {
        auto matches = rule.pattern.globalMatch(text);
        while (matches.hasNext()) {
            const auto m = matches.next();
            setFormat(static_cast<int>(m.capturedStart()), static_cast<int>(m.capturedLength()),
                      rule.format);
        }
    }
}

}  // namespace leme::gui::scripts
