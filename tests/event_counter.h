#pragma once
// Counts the events of one type that reach a watched object (its paints, its layout requests).

#include <QEvent>
#include <QObject>

namespace leme {

class EventCounter : public QObject {
  public:
    EventCounter(QObject* watched, QEvent::Type type) : type_(type) {
        watched->installEventFilter(this);
    }
    int count() const { return count_; }

  protected:
    bool eventFilter(QObject* /*watched*/, QEvent* event) override {
        if (event->type() == type_) ++count_;
        return false;
    }

  private:
    QEvent::Type type_;
    int count_ = 0;
};

}  // namespace leme
