#include "app/gui/frame_fields.h"

#include "kernel/field.h"

namespace leme::gui {

std::optional<std::size_t> findFieldIndex(const views::FrameLayout& layout,
                                          const std::string& path) {
    for (std::size_t i = 0; i < layout.fieldCount(); ++i) {
        if (layout.field(i).path() == path) return i;
    }
    return std::nullopt;
}

}  // namespace leme::gui
