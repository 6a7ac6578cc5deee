#include "app/gui/share/share_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/gui/share/qr_code.h"

namespace leme::gui::share {

SharePanel::SharePanel(QWidget* parent) : QWidget(parent) {
    where_ = new QComboBox(this);
    where_->addItem(tr("This computer only (127.0.0.1)"));
    where_->addItem(tr("The network (all interfaces)"));
    port_ = new QSpinBox(this);
    port_->setRange(0, 65535);
    port_->setValue(8080);
    port_->setSpecialValueText(tr("any free port"));
    port_->setObjectName(QStringLiteral("sharePort"));
    readOnly_ = new QCheckBox(tr("Clients watch only"), this);
    startStop_ = new QPushButton(tr("Start sharing"), this);
    startStop_->setObjectName(QStringLiteral("shareStartStop"));
    address_ = new QLineEdit(this);
    address_->setReadOnly(true);
    address_->setObjectName(QStringLiteral("shareAddress"));
    watchAddress_ = new QLineEdit(this);
    watchAddress_->setReadOnly(true);
    watchAddress_->setObjectName(QStringLiteral("shareWatchAddress"));
    token_ = new QLineEdit(this);
    token_->setReadOnly(true);
    token_->setObjectName(QStringLiteral("shareToken"));
    qr_ = new QLabel(this);
    qr_->setObjectName(QStringLiteral("shareQrCode"));
    qr_->setAlignment(Qt::AlignCenter);
    status_ = new QLabel(tr("Not shared."), this);
    status_->setWordWrap(true);
    status_->setObjectName(QStringLiteral("shareStatus"));
    clients_ = new QTableWidget(0, 5, this);
    clients_->setObjectName(QStringLiteral("shareClients"));
    clients_->setHorizontalHeaderLabels(
        {tr("Client"), tr("From"), tr("Steers"), tr("Commands"), tr("Malformed")});
    clients_->horizontalHeader()->setStretchLastSection(true);
    clients_->verticalHeader()->hide();
    clients_->setEditTriggers(QAbstractItemView::NoEditTriggers);

    auto* form = new QFormLayout;
    form->addRow(tr("Listen on"), where_);
    form->addRow(tr("Port"), port_);
    form->addRow(QString(), readOnly_);
    form->addRow(QString(), startStop_);
    form->addRow(tr("Address"), address_);
    form->addRow(tr("Watch only"), watchAddress_);
    form->addRow(tr("Token"), token_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(status_);
    layout->addWidget(qr_);
    layout->addWidget(clients_, 1);

    connect(startStop_, &QPushButton::clicked, this,
            [this] { Q_EMIT started_ ? stopRequested() : startRequested(); });
}

bool SharePanel::wantsNetwork() const { return where_->currentIndex() == 1; }
quint16 SharePanel::port() const { return static_cast<quint16>(port_->value()); }
bool SharePanel::readOnly() const { return readOnly_->isChecked(); }

void SharePanel::showStarted(const QString& pageUrl, const QString& token,
                             const QString& watchUrl) {
    started_ = true;
    startStop_->setText(tr("Stop sharing"));
    for (QWidget* w : {static_cast<QWidget*>(where_), static_cast<QWidget*>(port_),
                       static_cast<QWidget*>(readOnly_)}) {
        w->setEnabled(false);
    }
    address_->setText(pageUrl);
    address_->setCursorPosition(0);
    watchAddress_->setText(watchUrl);
    watchAddress_->setCursorPosition(0);
    token_->setText(token);
    token_->setCursorPosition(0);
    qr_->setPixmap(QPixmap::fromImage(qrCodeImage(pageUrl)));
    status_->setText(wantsNetwork() ? tr("Shared on the network: anyone with the token can %1.")
                                          .arg(readOnly() ? tr("watch") : tr("steer"))
                                    : tr("Shared with this computer only."));
}

void SharePanel::showStopped(const QString& message) {
    started_ = false;
    startStop_->setText(tr("Start sharing"));
    for (QWidget* w : {static_cast<QWidget*>(where_), static_cast<QWidget*>(port_),
                       static_cast<QWidget*>(readOnly_)}) {
        w->setEnabled(true);
    }
    address_->clear();
    watchAddress_->clear();
    token_->clear();
    qr_->clear();
    status_->setText(message);
    showClients({});
}

void SharePanel::showClients(const QList<remote::ClientStatus>& clients) {
    clients_->setRowCount(static_cast<int>(clients.size()));
    for (int row = 0; row < clients.size(); ++row) {
        const remote::ClientStatus& c = clients[row];
        const QStringList cells = {c.name, c.peer, c.readOnly ? tr("no") : tr("yes"),
                                   QString::number(c.commands), QString::number(c.malformed)};
        for (int column = 0; column < cells.size(); ++column) {
            clients_->setItem(row, column, new QTableWidgetItem(cells[column]));
        }
    }
}

int SharePanel::clientCount() const { return clients_->rowCount(); }

}  // namespace leme::gui::share
