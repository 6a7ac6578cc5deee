#include "app/gui/history/history_panel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>
#include <map>

#include "app/gui/history/session_controller.h"
#include "app/gui/history/span_bar_delegate.h"

namespace leme::gui {

namespace {
enum Column { kNode, kTitle, kSpan, kHorizon, kColumns };
constexpr int kHorizonSteps = 10000;
// The acceleration slider is logarithmic: position p gives 10^(p / 100), 0.01× to 1000×.
constexpr int kFactorSliderMin = -200;
constexpr int kFactorSliderMax = 300;

QString seconds(Nanoseconds t) { return QString::number(nanosecondsToSeconds(t), 'f', 1); }
}  // namespace

HistoryPanel::HistoryPanel(SessionController& controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
    setObjectName(QStringLiteral("HistoryPanel"));
    header_ = new QLabel(this);
    header_->setWordWrap(true);

    tree_ = new QTreeWidget(this);
    tree_->setColumnCount(kColumns);
    tree_->setHeaderLabels({tr("Node"), tr("Title"), tr("Span (s)"), tr("Horizon")});
    tree_->header()->setSectionResizeMode(kHorizon, QHeaderView::Stretch);
    tree_->setSelectionMode(QAbstractItemView::SingleSelection);
    bars_ = new SpanBarDelegate(tree_);
    tree_->setItemDelegateForColumn(kHorizon, bars_);
    connect(tree_, &QTreeWidget::itemSelectionChanged, this, &HistoryPanel::selectedChanged);

    auto button = [this](QStyle::StandardPixmap icon, const QString& tip) {
        auto* b = new QToolButton(this);
        b->setIcon(style()->standardIcon(icon));
        b->setToolTip(tip);
        return b;
    };
    toStart_ = button(QStyle::SP_MediaSkipBackward, tr("Go to the start of the node"));
    stepBack_ = button(QStyle::SP_MediaSeekBackward, tr("Previous recorded frame"));
    playBack_ = button(QStyle::SP_MediaPlay, tr("Play backward"));
    playBack_->setText(QStringLiteral("◀"));
    playBack_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    pause_ = button(QStyle::SP_MediaPause, tr("Pause the playback"));
    playForward_ = button(QStyle::SP_MediaPlay, tr("Play forward"));
    stepForward_ = button(QStyle::SP_MediaSeekForward, tr("Next recorded frame"));
    toEnd_ = button(QStyle::SP_MediaSkipForward, tr("Go to the end of the node"));
    time_ = new QLabel(this);
    time_->setMinimumWidth(120);
    connect(toStart_, &QToolButton::clicked, this,
            [this] { controller_.seek(controller_.firstTime()); });
    connect(toEnd_, &QToolButton::clicked, this,
            [this] { controller_.seek(controller_.lastTime()); });
    connect(stepBack_, &QToolButton::clicked, this, [this] { controller_.stepFrame(-1); });
    connect(stepForward_, &QToolButton::clicked, this, [this] { controller_.stepFrame(+1); });
    connect(playBack_, &QToolButton::clicked, this, [this] { play(-1); });
    connect(playForward_, &QToolButton::clicked, this, [this] { play(+1); });
    connect(pause_, &QToolButton::clicked, this, [this] { controller_.setPlaying(false); });

    horizon_ = new QSlider(Qt::Horizontal, this);
    horizon_->setRange(0, kHorizonSteps);
    horizon_->setToolTip(tr("Jump to a time of the node's history"));
    connect(horizon_, &QSlider::sliderPressed, this, [this] { draggingHorizon_ = true; });
    connect(horizon_, &QSlider::sliderReleased, this, [this] { draggingHorizon_ = false; });
    connect(horizon_, &QSlider::valueChanged, this, [this](int value) {
        const double span = double(controller_.lastTime() - controller_.firstTime());
        controller_.seek(controller_.firstTime() +
                         Nanoseconds(std::llround(span * value / kHorizonSteps)));
    });

    factorSlider_ = new QSlider(Qt::Horizontal, this);
    factorSlider_->setRange(kFactorSliderMin, kFactorSliderMax);
    factorSlider_->setToolTip(tr("Playback acceleration: simulated seconds per wall second"));
    factorEdit_ = new QDoubleSpinBox(this);
    factorEdit_->setRange(0.01, 1000.0);
    factorEdit_->setDecimals(2);
    factorEdit_->setPrefix(QStringLiteral("× "));
    factorEdit_->setKeyboardTracking(false);
    connect(factorSlider_, &QSlider::valueChanged, this, &HistoryPanel::setFactorFromSlider);
    connect(factorEdit_, &QDoubleSpinBox::valueChanged, this, [this](double factor) {
        const QSignalBlocker block(factorSlider_);
        factorSlider_->setValue(int(std::lround(100.0 * std::log10(factor))));
        const double sign = controller_.factor() < 0 ? -1.0 : 1.0;
        controller_.setFactor(sign * factor);
    });
    factorEdit_->setValue(1.0);

    branch_ = new QPushButton(tr("Branch here"), this);
    branch_->setToolTip(
        tr("Create a child node at the playback time and continue live from there"));
    connect(branch_, &QPushButton::clicked, this, [this] { controller_.branchHere(QString()); });

    title_ = new QLineEdit(this);
    connect(title_, &QLineEdit::editingFinished, this, [this] {
        if (!noteNode_.isEmpty()) controller_.setTitle(noteNode_, title_->text());
    });
    note_ = new QPlainTextEdit(this);
    note_->setPlaceholderText(tr("Notes on this node: what was tried, what was seen"));
    saveNote_ = new QPushButton(tr("Save note"), this);
    connect(saveNote_, &QPushButton::clicked, this, &HistoryPanel::saveNote);
    connect(note_->document(), &QTextDocument::modificationChanged, saveNote_,
            &QPushButton::setEnabled);

    auto* transport = new QHBoxLayout;
    for (QWidget* w : std::initializer_list<QWidget*>{toStart_, stepBack_, playBack_, pause_,
                                                      playForward_, stepForward_, toEnd_}) {
        transport->addWidget(w);
    }
    transport->addWidget(time_);
    transport->addStretch();
    transport->addWidget(branch_);
    auto* speed = new QHBoxLayout;
    speed->addWidget(new QLabel(tr("Speed:"), this));
    speed->addWidget(factorSlider_, 1);
    speed->addWidget(factorEdit_);
    auto* form = new QFormLayout;
    form->addRow(tr("Title:"), title_);
    form->addRow(tr("Note:"), note_);
    auto* box = new QVBoxLayout(this);
    box->addWidget(header_);
    box->addWidget(tree_, 2);
    box->addLayout(transport);
    box->addWidget(horizon_);
    box->addLayout(speed);
    box->addLayout(form, 1);
    box->addWidget(saveNote_, 0, Qt::AlignRight);

    connect(&controller_, &SessionController::changed, this, &HistoryPanel::rebuild);
    // Node ids repeat across sessions ("0" is every root): a note belongs to its session.
    connect(&controller_, &SessionController::aboutToSwitch, this, [this] {
        if (hasUnsavedNote()) saveNote();
        noteNode_.clear();
        noteSession_.clear();
    });
    connect(&controller_, &SessionController::playbackMoved, this, &HistoryPanel::showTime);
    rebuild();
}

void HistoryPanel::play(int direction) {
    controller_.setFactor(direction * factorEdit_->value());
    controller_.setPlaying(true);
}

void HistoryPanel::setFactorFromSlider(int position) {
    const double factor = std::pow(10.0, position / 100.0);
    const QSignalBlocker block(factorEdit_);
    factorEdit_->setValue(factor);
    const double sign = controller_.factor() < 0 ? -1.0 : 1.0;
    controller_.setFactor(sign * factor);
}

void HistoryPanel::rebuild() {
    rebuilding_ = true;
    const auto& nodes = controller_.nodes();
    tree_->clear();
    std::map<QString, QTreeWidgetItem*> items;
    double horizon = 1e-9;
    for (const SessionNode& n : nodes) horizon = std::max(horizon, nanosecondsToSeconds(n.end));
    bars_->setHorizon(horizon);
    QTreeWidgetItem* current = nullptr;
    for (const SessionNode& n : nodes) {
        const QString id = QString::fromStdString(n.id);
        auto parent = items.find(QString::fromStdString(n.parent));
        auto* item = parent == items.end() ? new QTreeWidgetItem(tree_)
                                           : new QTreeWidgetItem(parent->second);
        item->setText(kNode, id);
        item->setData(kNode, Qt::UserRole, id);
        item->setText(kTitle, QString::fromStdString(n.title));
        item->setText(kSpan, tr("%1 – %2").arg(seconds(n.start), seconds(n.end)));
        item->setData(kHorizon, SpanBarDelegate::kStartRole, nanosecondsToSeconds(n.start));
        item->setData(kHorizon, SpanBarDelegate::kEndRole, nanosecondsToSeconds(n.end));
        const bool isCurrent = id == controller_.currentNode();
        item->setData(kHorizon, SpanBarDelegate::kCurrentRole, isCurrent);
        if (isCurrent) current = item;
        items[id] = item;
    }
    tree_->expandAll();
    for (int c = 0; c < kHorizon; ++c) tree_->resizeColumnToContents(c);
    if (current) current->setSelected(true);
    rebuilding_ = false;

    switch (controller_.mode()) {
        case SessionController::Mode::Closed:
            header_->setText(
                tr("No session. File > Record session… records the run; File > Open "
                   "session… opens a recorded one."));
            break;
        case SessionController::Mode::Live:
            header_->setText(tr("Session %1").arg(controller_.directory()));
            break;
        case SessionController::Mode::Recording:
            header_->setText(tr("Recording node %1 into %2: the run is live.")
                                 .arg(controller_.currentNode(), controller_.directory()));
            break;
        case SessionController::Mode::Playback:
            header_->setText(tr("Playing back node %1 of %2: the views show the recording.")
                                 .arg(controller_.currentNode(), controller_.directory()));
            break;
    }
    // The editor follows the current node, unless the user is in the middle of a note.
    const bool otherNode =
        controller_.currentNode() != noteNode_ || controller_.directory() != noteSession_;
    if (otherNode && !hasUnsavedNote()) {
        noteNode_ = controller_.currentNode();
        noteSession_ = controller_.directory();
        note_->setPlainText(controller_.note(noteNode_));
        note_->document()->setModified(false);
    }
    for (const SessionNode& n : nodes) {
        if (QString::fromStdString(n.id) == noteNode_ && !title_->hasFocus()) {
            title_->setText(QString::fromStdString(n.title));
        }
    }
    refreshControls();
    showTime(controller_.playbackTime());
}

void HistoryPanel::refreshControls() {
    const bool playback = controller_.mode() == SessionController::Mode::Playback;
    for (QWidget* w :
         std::initializer_list<QWidget*>{toStart_, stepBack_, playBack_, pause_, playForward_,
                                         stepForward_, toEnd_, horizon_, branch_}) {
        w->setEnabled(playback);
    }
    pause_->setEnabled(playback && controller_.isPlaying());
    const bool hasNode = !noteNode_.isEmpty() && controller_.isOpen();
    title_->setEnabled(hasNode);
    note_->setEnabled(hasNode);
    saveNote_->setEnabled(hasNode && note_->document()->isModified());
}

void HistoryPanel::showTime(Nanoseconds t) {
    time_->setText(tr("t = %1 s").arg(seconds(t)));
    if (draggingHorizon_ || controller_.mode() != SessionController::Mode::Playback) return;
    const double span = double(controller_.lastTime() - controller_.firstTime());
    const int position =
        span > 0 ? int(std::lround(double(t - controller_.firstTime()) / span * kHorizonSteps)) : 0;
    const QSignalBlocker block(horizon_);
    horizon_->setValue(position);
    pause_->setEnabled(controller_.isPlaying());
}

void HistoryPanel::selectedChanged() {
    if (rebuilding_) return;
    const auto selected = tree_->selectedItems();
    if (selected.isEmpty()) return;
    const QString id = selected.first()->data(kNode, Qt::UserRole).toString();
    if (id == controller_.currentNode() &&
        controller_.mode() == SessionController::Mode::Playback) {
        return;
    }
    if (hasUnsavedNote()) saveNote();
    controller_.select(id);
}

bool HistoryPanel::hasUnsavedNote() const {
    return !noteNode_.isEmpty() && note_->document()->isModified();
}

void HistoryPanel::saveNote() {
    if (noteNode_.isEmpty()) return;
    controller_.setNote(noteNode_, note_->toPlainText());
    note_->document()->setModified(false);
}

}  // namespace leme::gui
