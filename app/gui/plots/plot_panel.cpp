#include "app/gui/plots/plot_panel.h"

#include <QAction>
#include <QChart>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QLineSeries>
#include <QMimeData>
#include <QSaveFile>
#include <QTextStream>
#include <QToolBar>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <map>

#include "app/gui/field_history.h"
#include "app/gui/frame_fields.h"
#include "app/gui/plots/plot_chart_view.h"
#include "app/gui/series_pen.h"
#include "kernel/field.h"
#include "views/model_tree_model.h"

namespace leme::gui::plots {

PlotPanel::PlotPanel(const FieldHistory* history, QWidget* parent)
    : QWidget(parent), history_(history) {
    setObjectName(QStringLiteral("PlotPanel"));
    trailing_.setSingleShot(true);
    connect(&trailing_, &QTimer::timeout, this, &PlotPanel::flush);
    chart_ = new QChart;
    chart_->legend()->setAlignment(Qt::AlignBottom);
    timeAxis_ = new QValueAxis(chart_);
    timeAxis_->setTitleText(tr("Time (s)"));
    valueAxis_ = new QValueAxis(chart_);
    chart_->addAxis(timeAxis_, Qt::AlignBottom);
    chart_->addAxis(valueAxis_, Qt::AlignLeft);
    view_ = new PlotChartView(chart_, this);
    view_->installEventFilter(this);
    connect(view_, &PlotChartView::userMoved, this, [this] {
        setFollowing(false);
        Q_EMIT activated();
    });
    setAcceptDrops(true);

    auto* bar = new QToolBar(this);
    pause_ = bar->addAction(tr("Pause"));
    pause_->setCheckable(true);
    connect(pause_, &QAction::toggled, this, &PlotPanel::setPaused);
    follow_ = bar->addAction(tr("Follow"));
    follow_->setCheckable(true);
    follow_->setChecked(true);
    follow_->setToolTip(
        tr("Fit the axes to the data as it comes; zoom (drag a rectangle, wheel) "
           "or pan (middle button, Shift+drag) to look closer"));
    connect(follow_, &QAction::toggled, this, &PlotPanel::setFollowing);
    bar->addAction(tr("Clear"), this, &PlotPanel::clearSeries);
    bar->addAction(tr("Export PNG…"), this, &PlotPanel::exportPngWithDialog);
    bar->addAction(tr("Export CSV…"), this, &PlotPanel::exportCsvWithDialog);
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(0, 0, 0, 0);
    box->setSpacing(0);
    box->addWidget(bar);
    box->addWidget(view_);
    chart_->setTitle(tr("Drag fields here from the model tree, or use its \"Plot\" action"));
}

void PlotPanel::setFrameLayout(const views::FrameLayout* layout) {
    for (Series& s : series_) {
        chart_->removeSeries(s.line);
        delete s.line;
    }
    series_.clear();
    paths_.clear();
    titles_.clear();
    layout_ = layout;
    empty_ = true;
    axesFitted_ = false;
    lastSerial_ = 0;
    lastTime_ = 0.0;
}

void PlotPanel::detachForReopen() {
    clearSeries();
    layout_ = nullptr;
    lastSerial_ = 0;
}

bool PlotPanel::reattach(const views::FrameLayout* layout) {
    if (!layout) return false;
    std::vector<std::size_t> fields;
    for (const Series& s : series_) {
        const auto index = findFieldIndex(*layout, s.fieldPath.toStdString());
        if (!index || s.element >= layout->field(*index).count()) return false;
        fields.push_back(*index);
    }
    for (std::size_t i = 0; i < series_.size(); ++i) series_[i].field = fields[i];
    layout_ = layout;
    for (Series& s : series_) showPast(s);
    fitAxes();
    return true;
}

void PlotPanel::showPast(Series& s) {
    if (!history_) return;
    QList<QPointF> past = history_->series(s.field, s.element);
    const bool firstData = empty_;
    if (!firstData) {
        while (!past.isEmpty() && past.last().x() > lastTime_) past.removeLast();
    }
    if (past.size() > kMaxPoints) past = past.mid(past.size() - kMaxPoints);
    for (const QPointF& point : past) widenRange(point.x(), point.y());
    if (!past.isEmpty() && firstData) lastTime_ = past.last().x();
    s.line->replace(past);
}

bool PlotPanel::addField(const QString& path) {
    if (!layout_) return false;
    // "Inst.Field" plots every element; "Inst.Field[k]" one, for a field too large to plot whole
    // (a thermal network's node, a table's entry).
    const auto address = parseFieldAddress(path.toStdString());
    if (!address) return false;
    const auto index = findFieldIndex(*layout_, address->path);
    if (!index) return false;
    for (const Series& s : series_) {
        if (s.field == *index && (!address->element || s.element == *address->element)) {
            return true;  // already plotted
        }
    }
    const Field& field = layout_->field(*index);
    std::size_t first = 0;
    std::size_t count = field.count();
    if (address->element) {
        if (*address->element >= field.count()) return false;
        first = *address->element;
        count = 1;
    } else if (field.count() == 0 || field.count() > FieldHistory::kMaxElementsPerField) {
        // One series per element: a grid of thousands of cells is for the 3D layers.
        return false;
    }
    const QString fieldPath = QString::fromStdString(address->path);
    // Many elements of one field: the legend says "[i]" and the chart's title the field, or the
    // legend elides eight long names to nothing (the CSV keeps the full names).
    const bool manyElements = count > kLegendFullNames;
    if (manyElements) titles_ << fieldPath;
    for (std::size_t e = first; e < first + count; ++e) {
        Series s{*index, e,
                 field.count() == 1 ? fieldPath : QStringLiteral("%1[%2]").arg(fieldPath).arg(e),
                 nullptr};
        s.fieldPath = fieldPath;
        s.line = new QLineSeries;
        s.line->setName(manyElements ? QStringLiteral("[%1]").arg(e) : s.name);
        showPast(s);
        chart_->addSeries(s.line);
        s.line->setPen(seriesPen(series_.size()));
        s.line->attachAxis(timeAxis_);
        s.line->attachAxis(valueAxis_);
        series_.push_back(s);
    }
    paths_ << path;
    chart_->setTitle(titles_.join(QStringLiteral(", ")));
    axesFitted_ = false;
    fitAxes();
    return true;
}

void PlotPanel::widenRange(double t, double v) {
    if (empty_) {
        minValue_ = maxValue_ = v;
        firstTime_ = t;
        empty_ = false;
    }
    firstTime_ = std::min(firstTime_, t);
    minValue_ = std::min(minValue_, v);
    maxValue_ = std::max(maxValue_, v);
}

void PlotPanel::fitAxes() {
    if (!following_ || empty_) return;
    // The axes move only when the data leaves them, and then with room to grow: every range
    // change makes the chart recompute every series, which at AFAP was most of the GUI
    // thread's time (test_gui_stall).
    if (!axesFitted_ || firstTime_ < timeAxis_->min() || lastTime_ > timeAxis_->max()) {
        // At least a second: a run's first point alone would give an axis of microseconds.
        const double span = std::max(lastTime_ - firstTime_, 1.0);
        timeAxis_->setRange(firstTime_, firstTime_ + span * kTimeHeadroom);
    }
    // Or when the data fills under a tenth of it: a run that starts at zero got +-1, and a
    // cycle time of a millisecond would stay a flat line at the bottom of that. The data's
    // extent only grows, so this refits once, not per point.
    const double extent = maxValue_ - minValue_;
    const bool loose = extent > 0.0 && extent < 0.1 * (valueAxis_->max() - valueAxis_->min());
    if (!axesFitted_ || loose || minValue_ < valueAxis_->min() || maxValue_ > valueAxis_->max()) {
        // A flat series gets 5 % of its size either side (or +-1 at zero), not +-1e-9.
        const double size = std::max(std::abs(minValue_), std::abs(maxValue_));
        const double margin = maxValue_ > minValue_ ? (maxValue_ - minValue_) * 0.05
                              : size > 0.0          ? size * 0.05
                                                    : 1.0;
        valueAxis_->setRange(minValue_ - margin, maxValue_ + margin);
    }
    axesFitted_ = true;
}

void PlotPanel::showFrame(const views::SimulationFrame& frame) {
    if (paused_ || series_.empty() || !layout_ || !layout_->holds(frame)) return;
    if (frame.serial == lastSerial_) return;
    lastSerial_ = frame.serial;
    const double t = double(frame.simulationTime) * 1e-9;
    if (!empty_ && t < lastTime_) clearSeries();  // the past was rewritten (restore, branch)
    if (!empty_ && t == lastTime_) return;
    for (Series& s : series_) {
        const double v = layout_->elementAsDouble(frame, s.field, s.element);
        widenRange(t, v);
        s.pending.append(QPointF(t, v));
    }
    lastTime_ = t;
    if (!flushed_.isValid() || flushed_.elapsed() >= kFlushMs) {
        flush();
    } else if (!trailing_.isActive()) {
        trailing_.start(int(kFlushMs - flushed_.elapsed()) + 1);
    }
}

void PlotPanel::flush() {
    trailing_.stop();
    flushed_.restart();
    for (Series& s : series_) {
        if (s.pending.isEmpty()) continue;
        // One replace, not an append: Qt 6.4 redraws the whole series once per appended point.
        QList<QPointF> all = s.line->points() + s.pending;
        // Full: every second point goes (the newest stays), so the plot keeps the whole run at a
        // resolution that halves as it grows, and a redraw stays cheap.
        while (all.size() > kMaxPoints) {
            QList<QPointF> half;
            half.reserve(all.size() / 2 + 1);
            for (qsizetype i = (all.size() - 1) % 2; i < all.size(); i += 2) half.append(all[i]);
            all = std::move(half);
        }
        s.line->replace(all);
        s.pending.clear();
    }
    fitAxes();
}

void PlotPanel::clearSeries() {
    for (Series& s : series_) {
        s.line->clear();
        s.pending.clear();
    }
    empty_ = true;
    axesFitted_ = false;
    lastTime_ = 0.0;
}

void PlotPanel::setFollowing(bool following) {
    following_ = following;
    axesFitted_ = false;
    if (follow_->isChecked() != following) follow_->setChecked(following);
    fitAxes();
}

void PlotPanel::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasFormat(
            QString::fromLatin1(views::ModelTreeModel::kFieldPathsMimeType)))
        event->acceptProposedAction();
}

void PlotPanel::dropEvent(QDropEvent* event) {
    const QByteArray paths =
        event->mimeData()->data(QString::fromLatin1(views::ModelTreeModel::kFieldPathsMimeType));
    bool added = false;
    for (const QString& path :
         QString::fromUtf8(paths).split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        added = addField(path) || added;
    if (added) {
        event->acceptProposedAction();
        Q_EMIT activated();
    }
}

bool PlotPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == view_ && event->type() == QEvent::FocusIn) Q_EMIT activated();
    return QWidget::eventFilter(watched, event);
}

void PlotPanel::setPaused(bool paused) {
    paused_ = paused;
    if (pause_->isChecked() != paused) pause_->setChecked(paused);
}

int PlotPanel::pointCount() const {
    int n = 0;
    for (const Series& s : series_) n += int(s.line->count() + s.pending.size());
    return n;
}

QList<QPointF> PlotPanel::points(int series) const {
    if (series < 0 || series >= int(series_.size())) return {};
    const Series& s = series_[std::size_t(series)];
    return s.line->points() + s.pending;
}

bool PlotPanel::exportPng(const QString& file) { return view_->grab().save(file, "PNG"); }

bool PlotPanel::exportCsv(const QString& file) const {
    QSaveFile out(file);  // the previous file stays whole until the new one is complete
    if (!out.open(QIODevice::WriteOnly | QIODevice::Text)) return false;
    QTextStream text(&out);
    // One row per time, one column per series (every series gets a point per frame).
    text << "time_s";
    std::map<double, std::vector<QString>> rows;
    for (std::size_t i = 0; i < series_.size(); ++i) {
        text << ',' << series_[i].name;
        for (const QPointF& p : points(int(i))) {
            auto& row = rows[p.x()];
            row.resize(series_.size());
            row[i] = QString::number(p.y(), 'g', 17);
        }
    }
    text << '\n';
    for (const auto& [time, values] : rows) {
        text << QString::number(time, 'g', 15);
        for (std::size_t i = 0; i < series_.size(); ++i) {
            text << ',' << (i < values.size() ? values[i] : QString());
        }
        text << '\n';
    }
    text.flush();
    return text.status() == QTextStream::Ok && out.commit();
}

void PlotPanel::exportPngWithDialog() {
    const QString file =
        files_.fileToSave(tr("Export plot"), QStringLiteral("plot.png"), tr("PNG images (*.png)"));
    if (!file.isEmpty()) exportPng(file);
}

void PlotPanel::exportCsvWithDialog() {
    const QString file = files_.fileToSave(tr("Export plot data"), QStringLiteral("plot.csv"),
                                           tr("CSV files (*.csv)"));
    if (!file.isEmpty()) exportCsv(file);
}

}  // namespace leme::gui::plots
