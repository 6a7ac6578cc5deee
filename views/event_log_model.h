#pragma once
// The kernel's and the models' log messages (thesis Fig 5.13) as a table: simulation time, level,
// source, message. Keeps the newest entries up to a limit so a chatty run cannot eat the memory.

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>
#include <deque>
#include <vector>

#include "kernel/logger.h"

namespace leme::views {

class EventLogModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { TimeColumn, LevelColumn, SourceColumn, MessageColumn, ColumnCount };
    static constexpr int LevelRole = Qt::UserRole + 1;

    explicit EventLogModel(std::size_t limit = 50000, QObject* parent = nullptr);
    std::size_t limit() const { return limit_; }

    void append(const std::vector<LogEntry>& entries);
    void clear();
    const LogEntry& entry(int row) const { return entries_[static_cast<std::size_t>(row)]; }
    static QString levelText(LogLevel level);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

  private:
    std::size_t limit_;
    std::deque<LogEntry> entries_;
};

// Shows the levels that are switched on and the rows whose source or message contain a text.
class EventLogFilter : public QSortFilterProxyModel {
    Q_OBJECT
  public:
    explicit EventLogFilter(QObject* parent = nullptr);
    void setLevelShown(LogLevel level, bool shown);
    bool isLevelShown(LogLevel level) const;
    void setText(const QString& text);

  protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

  private:
    unsigned levelMask_ = 0x1f;
    QString text_;
};

}  // namespace leme::views
