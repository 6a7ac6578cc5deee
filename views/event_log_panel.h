#pragma once
// The event viewer: log messages with per-level and text filters, following the tail, exported to
// a text file in the kernel's own line format.

#include <QWidget>
#include <vector>

#include "kernel/logger.h"

class QCheckBox;
class QLineEdit;
class QTableView;

namespace leme::views {

class EventLogFilter;
class EventLogModel;

class EventLogPanel : public QWidget {
    Q_OBJECT
  public:
    explicit EventLogPanel(QWidget* parent = nullptr);

    void append(const std::vector<LogEntry>& entries);
    void clear();
    // Writes the rows the filters show. Returns false with `error` set when it cannot write.
    bool exportTo(const QString& fileName, QString& error) const;
    void exportWithDialog();

    EventLogModel* model() const { return model_; }
    EventLogFilter* filter() const { return filter_; }
    QTableView* view() const { return view_; }

  private:
    EventLogModel* model_;
    EventLogFilter* filter_;
    QTableView* view_;
    QLineEdit* text_;
    QCheckBox* follow_;
};

}  // namespace leme::views
