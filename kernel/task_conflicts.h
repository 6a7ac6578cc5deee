#pragma once
// Which tasks of one instant must wait for which, so that running them on several threads gives
// the bits of running them one after the other in schedule order (docs/design.md, "Threads").
// A later task waits for an earlier one when
//   - it reads what the earlier one writes: a link into one of its models from one of the
//     earlier task's models (the value of this instant);
//   - the earlier one reads what it writes: a link the other way (the earlier task must copy the
//     value of the previous instant before it is overwritten);
//   - both run entry points of one model (a model and its children are one memory), unless the
//     model declares the two entry points independent.
// Nothing else is shared during an instant: models reach each other only through links, and
// steering, forcing and the clock change only between instants.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "kernel/scheduler.h"

namespace leme {

class TaskConflicts {
  public:
    // Forgets what it knows of the tasks' models and links (after a link or unlink).
    void invalidate() { footprints_.clear(); }
    bool conflict(const Task& earlier, const Task& later);
    // For tasks in schedule order: for each, the indices of the earlier ones it waits for.
    void waits(const std::vector<Task*>& tasks, std::vector<std::vector<std::uint32_t>>& out);

  private:
    struct Touch {
        int model;  // the root model, numbered by name
        const EntryPoint* entryPoint;
    };
    struct Footprint {
        std::vector<Touch> touches;
        std::vector<int> reads;  // root models read through links, sorted
        std::vector<int> roots;  // root models touched, sorted
    };
    const Footprint& footprint(const Task& task);
    int modelNumber(const std::string& rootName);

    std::map<const Task*, Footprint> footprints_;
    std::map<std::string, int> numbers_;
};

}  // namespace leme
