#pragma once
// The Share dock: where the server listens, the address and token to give, a QR code of the
// page for a phone, and who is connected (docs/remote.md).

#include <QList>
#include <QWidget>

#include "remote/client_session.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace leme::gui::share {

class SharePanel : public QWidget {
    Q_OBJECT
  public:
    explicit SharePanel(QWidget* parent = nullptr);

    bool wantsNetwork() const;  // all interfaces, not this computer only
    quint16 port() const;
    bool readOnly() const;

    // `watchUrl`: the page with the viewer token, for those who may only watch.
    void showStarted(const QString& pageUrl, const QString& token, const QString& watchUrl);
    void showStopped(const QString& message);
    void showClients(const QList<remote::ClientStatus>& clients);
    int clientCount() const;

  Q_SIGNALS:
    void startRequested();
    void stopRequested();

  private:
    QComboBox* where_;
    QSpinBox* port_;
    QCheckBox* readOnly_;
    QPushButton* startStop_;
    QLineEdit* address_;
    QLineEdit* watchAddress_;
    QLineEdit* token_;
    QLabel* qr_;
    QLabel* status_;
    QTableWidget* clients_;
    bool started_ = false;
};

}  // namespace leme::gui::share
