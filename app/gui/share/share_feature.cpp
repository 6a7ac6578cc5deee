#include "app/gui/share/share_feature.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QNetworkInterface>

#include "app/gui/share/share_panel.h"
#include "app/gui/simulation_worker.h"
#include "remote/access_token.h"

namespace leme::gui::share {

namespace {

// The address a phone on the same network reaches this machine at.
QString networkAddress() {
    for (const QHostAddress& a : QNetworkInterface::allAddresses()) {
        if (!a.isLoopback() && a.protocol() == QAbstractSocket::IPv4Protocol) return a.toString();
    }
    return QStringLiteral("127.0.0.1");
}

}  // namespace

ShareFeature::ShareFeature(const WorkbenchContext& context)
    : WorkbenchFeature(context),
      token_(remote::generateToken()),
      viewerToken_(remote::generateToken()) {
    panel_ = new SharePanel(window());
    dock_ = addDock(panel_, tr("Share"), QStringLiteral("ShareDock"), Qt::RightDockWidgetArea);
    dock_->hide();
    action_ = new QAction(tr("&Share the simulation..."), this);
    action_->setObjectName(QStringLiteral("shareAction"));
    connect(action_, &QAction::triggered, this, [this] {
        dock_->show();
        dock_->raise();
    });
    connect(panel_, &SharePanel::startRequested, this, &ShareFeature::start);
    connect(panel_, &SharePanel::stopRequested, this, [this] {
        stop();
        panel_->showStopped(tr("Not shared."));
    });
    refresh_.setInterval(1000);
    connect(&refresh_, &QTimer::timeout, this, &ShareFeature::refreshClients);
}

ShareFeature::~ShareFeature() { server_.reset(); }

void ShareFeature::start() {
    Simulator* simulator = worker()->postTarget();
    if (!simulator) {
        panel_->showStopped(tr("Open a scenario first."));
        return;
    }
    remote::ServerOptions options;
    options.token = token_;
    options.viewerToken = viewerToken_;
    options.readOnly = panel_->readOnly();
    options.listen.port = panel_->port();
    if (panel_->wantsNetwork()) {
        options.listen.address = QHostAddress(QHostAddress::AnyIPv4);
        options.listen.explicitAddress = true;
    }
    server_ = std::make_unique<remote::SteeringServer>(*simulator, options);
    QString error;
    if (!server_->start(error)) {
        server_.reset();
        panel_->showStopped(tr("Not shared: %1").arg(error));
        return;
    }
    connect(server_.get(), &remote::SteeringServer::clientsChanged, this,
            &ShareFeature::refreshClients);
    QUrl url = server_->pageUrl();
    QUrl watchUrl = server_->viewerPageUrl();
    if (panel_->wantsNetwork()) {
        url.setHost(networkAddress());
        watchUrl.setHost(networkAddress());
    }
    panel_->showStarted(url.toString(), token_, watchUrl.toString());
    refresh_.start();
}

void ShareFeature::stop() {
    refresh_.stop();
    server_.reset();
}

void ShareFeature::opened() {
    if (!shareAgain_) return;
    shareAgain_ = false;
    start();
}

void ShareFeature::closing() {
    // The server points into the simulator that is going.
    shareAgain_ = server_ != nullptr;
    stop();
    if (shareAgain_) panel_->showStopped(tr("The scenario closed; the next one is shared too."));
}

void ShareFeature::refreshClients() {
    if (server_) panel_->showClients(server_->clients());
}

}  // namespace leme::gui::share
