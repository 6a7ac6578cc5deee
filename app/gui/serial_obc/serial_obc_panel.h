#pragma once
// The serial OBC panel (issue 9): the ports libserialport finds, the line settings, connect and
// disconnect as steering commands on the ObcIF model's parameters (so they are journaled and
// refused by the same rules), and the link's statistics and last frames from the frames the
// workbench receives. The link's log lines reach the event log through the logger.

#include <QHash>
#include <QList>
#include <QString>
#include <QWidget>
#include <utility>
#include <vector>

#include "views/command_sender.h"
#include "views/simulation_frame.h"
#include "widgets/readout_label.h"

class QComboBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace leme::gui::serial_obc {

class SerialObcPanel : public QWidget {
    Q_OBJECT
  public:
    explicit SerialObcPanel(views::CommandSender* sender, QWidget* parent = nullptr);

    // The scenario's layout; the panel works on the first model with an ObcIF_P_Device field.
    void setFrameLayout(const views::FrameLayout* layout);
    void showFrame(const views::SimulationFrame& frame);
    bool hasLink() const { return !prefix_.isEmpty(); }
    void refreshPorts();

  private:
    void connectLink();
    void disconnectLink();
    // Sets ObcIF's fields (name, value text) in this order, each once the one before is applied;
    // nothing is sent when a value does not read, and the first refusal stops the rest.
    void setFields(const QList<std::pair<QString, QString>>& fields);
    void sendInOrder(std::vector<SteeringCommand> commands, std::size_t next);
    QString text(const views::SimulationFrame& frame, const QString& name) const;
    double number(const views::SimulationFrame& frame, const QString& name) const;
    static QString spacedHex(const QString& hex);

    views::CommandSender* sender_;
    const views::FrameLayout* layout_ = nullptr;
    QString prefix_;  // "ObcIF." for the instance found
    QHash<QString, std::size_t> index_;
    QComboBox* port_;
    QComboBox* baud_;
    QComboBox* parity_;
    QComboBox* flow_;
    QPushButton* connect_;
    QPushButton* disconnect_;
    QLabel* state_;
    widgets::ReadoutLabel* stats_;  // at the frame rate
    QLabel* answer_;
    QPlainTextEdit* frames_;
};

}  // namespace leme::gui::serial_obc
