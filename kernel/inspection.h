#pragma once
// What a model shows a viewer without publishing it as fields: a large table (an albedo grid's
// thousands of cells) that would cost too much to copy into every frame and that nothing in the
// simulation reads. A viewer asks for it by topic on the simulation thread and gets a copy, so
// a view needs no model's class (thesis Fig 5.4: viewers see the model through its interface).

#include <string>
#include <vector>

namespace leme {

struct InspectionTable {
    std::size_t rows = 0;  // a grid's shape (rows × columns cells), or rows = count, columns = 1
    std::size_t columns = 0;
    std::vector<std::string> names;               // the quantities
    std::vector<std::vector<double>> quantities;  // one per name, rows × columns values, row-major
    const std::vector<double>* quantity(const std::string& name) const {
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (names[i] == name) return &quantities[i];
        }
        return nullptr;
    }
};

class Inspectable {
  public:
    virtual ~Inspectable() = default;
    // Fills `table` for a topic this model answers; false for any other topic.
    virtual bool inspect(const std::string& topic, InspectionTable& table) const = 0;
};

}  // namespace leme
