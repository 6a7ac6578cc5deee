#pragma once
// The pen of a plot's n-th series: ten colours that stay apart on a white chart (Tableau 10),
// then the same ten dashed, then dotted. Qt Charts' themes have five, so the eight CSS currents
// or the tasks of the scheduler plot came back in colours already used.

#include <QPen>
#include <cstddef>

namespace leme::gui {

QPen seriesPen(std::size_t index);

}  // namespace leme::gui
