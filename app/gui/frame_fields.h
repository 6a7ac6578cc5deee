#pragma once
// Finding fields of the running scenario by path in a frame's layout, for the panels that read
// named outputs (the 3D views) or user-chosen ones (the plots).

#include <QString>
#include <optional>
#include <string>

#include "views/simulation_frame.h"

namespace leme::gui {

// The index of the field `path` in `layout`, if the scenario has it.
std::optional<std::size_t> findFieldIndex(const views::FrameLayout& layout,
                                          const std::string& path);

}  // namespace leme::gui
