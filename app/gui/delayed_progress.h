#pragma once
// A progress dialog for work that is usually quick: made and shown only if the work is still
// going a second after it began. Made at once, a QProgressDialog (its label, bar and layout)
// was 3 to 4 ms of every branch's reload and of every select in the history, work that takes a
// few ms in all.

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

class QProgressDialog;
class QWidget;

namespace leme::gui {

class DelayedProgress : public QObject {
    Q_OBJECT
  public:
    static constexpr int kShownAfterMs = 1000;

    // The dialog is window-modal on `window`, and owned by it.
    explicit DelayedProgress(QWidget* window);
    ~DelayedProgress() override;

    // Work began (again): `text` is shown if it lasts. A dialog already shown takes the text.
    void start(const QString& text);
    // The work is over: the dialog, if there is one, goes.
    void finish();

  private:
    void show();

    QWidget* window_;
    QTimer timer_;
    QString text_;
    QPointer<QProgressDialog> dialog_;
};

}  // namespace leme::gui
