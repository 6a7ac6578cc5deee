#include "views/event_log_model.h"

#include <QBrush>
#include <QColor>
#include <algorithm>

#include "kernel/sim_time.h"

namespace leme::views {

EventLogModel::EventLogModel(std::size_t limit, QObject* parent)
    : QAbstractTableModel(parent), limit_(limit) {}

QString EventLogModel::levelText(LogLevel level) {
    switch (level) {
        case LogLevel::Info:
            return tr("info");
        case LogLevel::Warning:
            return tr("warning");
        case LogLevel::Error:
            return tr("error");
        case LogLevel::Event:
            return tr("event");
        case LogLevel::Debug:
            return tr("debug");
    }
    return {};
}

void EventLogModel::append(const std::vector<LogEntry>& entries) {
    if (entries.empty()) return;
    // Drop the oldest first, in one block, so the view does not shuffle row by row.
    const std::size_t total = entries_.size() + entries.size();
    if (total > limit_) {
        const std::size_t drop = std::min(entries_.size(), total - limit_);
        if (drop > 0) {
            beginRemoveRows({}, 0, static_cast<int>(drop) - 1);
            entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(drop));
            endRemoveRows();
        }
    }
    const std::size_t keep = std::min(entries.size(), limit_);
    const auto first = entries.end() - static_cast<std::ptrdiff_t>(keep);
    const int row = static_cast<int>(entries_.size());
    beginInsertRows({}, row, row + static_cast<int>(keep) - 1);
    entries_.insert(entries_.end(), first, entries.end());
    endInsertRows();
}

void EventLogModel::clear() {
    beginResetModel();
    entries_.clear();
    endResetModel();
}

int EventLogModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(entries_.size());
}

int EventLogModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant EventLogModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const LogEntry& e = entry(index.row());
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case TimeColumn:
                return QString::fromStdString(formatSeconds(e.simulationTime));
            case LevelColumn:
                return levelText(e.level);
            case SourceColumn:
                return QString::fromStdString(e.source);
            case MessageColumn:
                return QString::fromStdString(e.message);
            default:
                return {};
        }
    }
    if (role == Qt::ForegroundRole && index.column() == LevelColumn) {
        switch (e.level) {
            case LogLevel::Warning:
                return QBrush(QColor(0xb0, 0x70, 0x00));
            case LogLevel::Error:
                return QBrush(QColor(0xc0, 0x10, 0x10));
            case LogLevel::Event:
                return QBrush(QColor(0x10, 0x50, 0xb0));
            case LogLevel::Debug:
                return QBrush(QColor(0x70, 0x70, 0x70));
            case LogLevel::Info:
                return {};
        }
    }
    if (role == Qt::TextAlignmentRole && index.column() == TimeColumn) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role == LevelRole) return static_cast<int>(e.level);
    return {};
}

QVariant EventLogModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case TimeColumn:
            return tr("Time (s)");
        case LevelColumn:
            return tr("Level");
        case SourceColumn:
            return tr("Source");
        case MessageColumn:
            return tr("Message");
        default:
            return {};
    }
}

EventLogFilter::EventLogFilter(QObject* parent) : QSortFilterProxyModel(parent) {}

void EventLogFilter::setLevelShown(LogLevel level, bool shown) {
    const unsigned bit = 1u << static_cast<unsigned>(level);
    levelMask_ = shown ? (levelMask_ | bit) : (levelMask_ & ~bit);
    invalidateFilter();
}

bool EventLogFilter::isLevelShown(LogLevel level) const {
    return (levelMask_ & (1u << static_cast<unsigned>(level))) != 0;
}

void EventLogFilter::setText(const QString& text) {
    text_ = text;
    invalidateFilter();
}

bool EventLogFilter::filterAcceptsRow(int sourceRow, const QModelIndex&) const {
    const auto* log = static_cast<const EventLogModel*>(sourceModel());
    const LogEntry& e = log->entry(sourceRow);
    if (!isLevelShown(e.level)) return false;
    if (text_.isEmpty()) return true;
    return QString::fromStdString(e.source).contains(text_, Qt::CaseInsensitive) ||
           QString::fromStdString(e.message).contains(text_, Qt::CaseInsensitive);
}

}  // namespace leme::views
