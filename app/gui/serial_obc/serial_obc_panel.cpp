#include "app/gui/serial_obc/serial_obc_panel.h"

#include <QComboBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPushButton>
#include <QVBoxLayout>

#include "kernel/field.h"
#include "kernel/literal.h"
#include "kernel/steering_command.h"
#include "models/hitl/serial_port.h"

namespace leme::gui::serial_obc {

SerialObcPanel::SerialObcPanel(views::CommandSender* sender, QWidget* parent)
    : QWidget(parent), sender_(sender) {
    port_ = new QComboBox(this);
    port_->setObjectName(QStringLiteral("port"));
    port_->setEditable(true);  // a pseudo-terminal is not in libserialport's list
    port_->setToolTip(tr("Serial device of the on-board computer"));
    auto* refresh = new QPushButton(tr("Refresh"), this);
    connect(refresh, &QPushButton::clicked, this, &SerialObcPanel::refreshPorts);
    baud_ = new QComboBox(this);
    for (int rate : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600}) {
        baud_->addItem(QString::number(rate));
    }
    baud_->setCurrentText(QStringLiteral("115200"));
    parity_ = new QComboBox(this);
    parity_->addItem(tr("None"), QStringLiteral("None"));
    parity_->addItem(tr("Odd"), QStringLiteral("Odd"));
    parity_->addItem(tr("Even"), QStringLiteral("Even"));
    flow_ = new QComboBox(this);
    flow_->addItem(tr("None"), QStringLiteral("None"));
    flow_->addItem(tr("RTS/CTS"), QStringLiteral("RtsCts"));
    flow_->addItem(tr("XON/XOFF"), QStringLiteral("XonXoff"));
    connect_ = new QPushButton(tr("Connect"), this);
    connect_->setObjectName(QStringLiteral("connect"));
    disconnect_ = new QPushButton(tr("Disconnect"), this);
    disconnect_->setObjectName(QStringLiteral("disconnect"));
    connect(connect_, &QPushButton::clicked, this, &SerialObcPanel::connectLink);
    connect(disconnect_, &QPushButton::clicked, this, &SerialObcPanel::disconnectLink);

    state_ = new QLabel(this);
    state_->setObjectName(QStringLiteral("state"));
    stats_ = new widgets::ReadoutLabel(this);
    stats_->setObjectName(QStringLiteral("stats"));
    stats_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    answer_ = new QLabel(this);
    answer_->setObjectName(QStringLiteral("answer"));
    answer_->setWordWrap(true);
    frames_ = new QPlainTextEdit(this);
    frames_->setObjectName(QStringLiteral("frames"));
    frames_->setReadOnly(true);
    frames_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    frames_->setMaximumBlockCount(8);

    auto* portRow = new QHBoxLayout;
    portRow->addWidget(port_, 1);
    portRow->addWidget(refresh);
    auto* form = new QFormLayout;
    form->addRow(tr("Port"), portRow);
    form->addRow(tr("Baud"), baud_);
    form->addRow(tr("Parity"), parity_);
    form->addRow(tr("Flow control"), flow_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(connect_);
    buttons->addWidget(disconnect_);
    buttons->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(state_);
    layout->addWidget(stats_);
    layout->addWidget(answer_);
    layout->addWidget(new QLabel(tr("Last frames (hexadecimal)"), this));
    layout->addWidget(frames_, 1);
    refreshPorts();
    setFrameLayout(nullptr);
}

void SerialObcPanel::refreshPorts() {
    const QString current = port_->currentText();
    port_->clear();
    for (const std::string& name : models::SerialPort::listPorts()) {
        port_->addItem(QString::fromStdString(name));
    }
    port_->setCurrentText(current);
}

void SerialObcPanel::setFrameLayout(const views::FrameLayout* layout) {
    layout_ = layout;
    prefix_.clear();
    index_.clear();
    for (std::size_t i = 0; layout && i < layout->fieldCount(); ++i) {
        const QString path = QString::fromStdString(layout->field(i).path());
        if (prefix_.isEmpty() && path.endsWith(QStringLiteral(".ObcIF_P_Device"))) {
            prefix_ = path.left(path.size() - QStringLiteral("ObcIF_P_Device").size());
        }
        index_.insert(path, i);
    }
    const bool on = hasLink();
    for (QWidget* w : {static_cast<QWidget*>(port_), static_cast<QWidget*>(baud_),
                       static_cast<QWidget*>(parity_), static_cast<QWidget*>(flow_),
                       static_cast<QWidget*>(connect_), static_cast<QWidget*>(disconnect_)}) {
        w->setEnabled(on);
    }
    state_->setText(on ? QString() : tr("This scenario has no ObcIF model."));
    stats_->setReadout(QString());
    frames_->clear();
}

void SerialObcPanel::setFields(const QList<std::pair<QString, QString>>& fields) {
    // Every value is read first: one that is not a value sends nothing.
    std::vector<SteeringCommand> commands;
    for (const auto& [name, value] : fields) {
        LiteralError error;
        const auto literal = parseLiteral(value.toStdString(), &error);
        if (!literal) {
            answer_->setText(
                tr("refused: %1%2: %3").arg(prefix_, name, QString::fromStdString(error.message)));
            return;
        }
        SteeringCommand command;
        command.action = SteeringAction::Set;
        command.target = (prefix_ + name).toStdString();
        command.value = *literal;
        commands.push_back(std::move(command));
    }
    sendInOrder(std::move(commands), 0);
}

void SerialObcPanel::sendInOrder(std::vector<SteeringCommand> commands, std::size_t next) {
    if (next >= commands.size()) return;
    const SteeringCommand command = commands[next];
    QPointer<SerialObcPanel> self(this);
    // The next one only once this one is applied: a refused device does not connect the old one.
    sender_->send(command, [self, commands = std::move(commands), next](const Result& r) mutable {
        if (!self) return;
        if (!r) {
            self->answer_->setText(tr("refused: %1").arg(QString::fromStdString(r.message)));
            return;
        }
        self->sendInOrder(std::move(commands), next + 1);
    });
}

void SerialObcPanel::connectLink() {
    if (!hasLink()) return;
    answer_->clear();
    // Settings first (refused while a port is open), then the switch.
    setFields({{QStringLiteral("ObcIF_P_Device"),
                QString::fromStdString(quoteString(port_->currentText().trimmed().toStdString()))},
               {QStringLiteral("ObcIF_P_Baud"), baud_->currentText()},
               {QStringLiteral("ObcIF_P_Parity"), parity_->currentData().toString()},
               {QStringLiteral("ObcIF_P_FlowControl"), flow_->currentData().toString()},
               {QStringLiteral("ObcIF_P_Connect"), QStringLiteral("true")}});
}

void SerialObcPanel::disconnectLink() {
    if (!hasLink()) return;
    answer_->clear();
    setFields({{QStringLiteral("ObcIF_P_Connect"), QStringLiteral("false")}});
}

QString SerialObcPanel::text(const views::SimulationFrame& frame, const QString& name) const {
    const auto it = index_.find(prefix_ + name);
    return it == index_.end() ? QString() : layout_->valueText(frame, *it);
}

double SerialObcPanel::number(const views::SimulationFrame& frame, const QString& name) const {
    const auto it = index_.find(prefix_ + name);
    return it == index_.end() ? 0.0 : layout_->elementAsDouble(frame, *it, 0);
}

QString SerialObcPanel::spacedHex(const QString& quoted) {
    QString hex = quoted;
    hex.remove(QLatin1Char('"'));
    QString out;
    for (qsizetype i = 0; i < hex.size(); i += 2) {
        if (i) out += QLatin1Char(' ');
        out += hex.mid(i, 2);
    }
    return out;
}

void SerialObcPanel::showFrame(const views::SimulationFrame& frame) {
    if (!hasLink() || !layout_ || !layout_->holds(frame) || !isVisible()) return;
    if (port_->currentText().isEmpty() && !port_->hasFocus()) {
        // The scenario's device, until the user picks another.
        const auto device =
            parseLiteral(text(frame, QStringLiteral("ObcIF_P_Device")).toStdString());
        if (device && !device->items.empty()) {
            port_->setCurrentText(QString::fromStdString(device->items.front()));
        }
    }
    const bool connected = number(frame, QStringLiteral("ObcIF_Y_Connected")) != 0;
    const bool fault = number(frame, QStringLiteral("ObcIF_Y_LinkFault")) != 0;
    connect_->setEnabled(!connected);
    disconnect_->setEnabled(connected || number(frame, QStringLiteral("ObcIF_P_Connect")) != 0);
    QString state = connected
                        ? tr("Connected to %1").arg(text(frame, QStringLiteral("ObcIF_P_Device")))
                        : tr("Not connected");
    if (fault) state += QStringLiteral(" — ") + tr("LINK FAULT: commands held");
    state_->setText(state);
    // A style sheet set again repolishes the label, at every frame: only a change is set.
    const QString stateStyle =
        fault ? QStringLiteral("color: #c0392b; font-weight: bold") : QString();
    if (state_->styleSheet() != stateStyle) state_->setStyleSheet(stateStyle);
    stats_->setReadout(
        tr("Frames sent %1, received %2, bad %3, garbage bytes %4, dropped %5\n"
           "Round trip %6 ms, OBC cycle %7, last commands %8 s ago\nTorque %9 N·m")
            .arg(text(frame, QStringLiteral("ObcIF_Y_FramesSent")),
                 text(frame, QStringLiteral("ObcIF_Y_FramesReceived")),
                 text(frame, QStringLiteral("ObcIF_Y_BadFrames")),
                 text(frame, QStringLiteral("ObcIF_Y_GarbageBytes")),
                 text(frame, QStringLiteral("ObcIF_Y_DroppedFrames")),
                 QString::number(1000.0 * number(frame, QStringLiteral("ObcIF_Y_RoundTrip")), 'f',
                                 1),
                 text(frame, QStringLiteral("ObcIF_Y_ObcCycle")),
                 QString::number(number(frame, QStringLiteral("ObcIF_Y_CommandAge")), 'f', 1),
                 text(frame, QStringLiteral("ObcIF_Y_Torque_B"))));
    const QString sent = spacedHex(text(frame, QStringLiteral("ObcIF_Y_LastSentHex")));
    const QString received = spacedHex(text(frame, QStringLiteral("ObcIF_Y_LastReceivedHex")));
    frames_->setPlainText(tr("sent      %1\nreceived  %2").arg(sent, received));
}

}  // namespace leme::gui::serial_obc
