#pragma once
// Share: the remote steering server (remote/, docs/remote.md) on the simulation the workbench
// is running, so a browser, a phone or a colleague can watch and steer it. Commands from
// clients go through the kernel's queue like the workbench's own, journaled with their names.

#include <QAction>
#include <QPointer>
#include <QTimer>
#include <memory>

#include "app/gui/workbench_feature.h"
#include "remote/steering_server.h"

class QDockWidget;

namespace leme::gui::share {

class SharePanel;

class ShareFeature : public WorkbenchFeature {
    Q_OBJECT
  public:
    explicit ShareFeature(const WorkbenchContext& context);
    ~ShareFeature() override;

    QList<QAction*> simulationActions() const override { return {action_}; }
    void opened() override;
    void closing() override;

    QAction* action() const { return action_; }
    SharePanel* panel() const { return panel_; }
    // Null while not shared.
    const remote::SteeringServer* server() const { return server_.get(); }
    void start();
    void stop();

  private:
    void refreshClients();

    QAction* action_;
    SharePanel* panel_;
    QDockWidget* dock_;
    std::unique_ptr<remote::SteeringServer> server_;
    QString token_;            // one for the workbench's life, so clients can come back
    QString viewerToken_;      // the same, for clients that may only watch
    bool shareAgain_ = false;  // shared when the scenario closed: share the next one too
    QTimer refresh_;           // the clients' counters
};

}  // namespace leme::gui::share
