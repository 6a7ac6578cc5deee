#pragma once
// Glob matching on field paths: '*' matches any run of characters (also '/' and '.'), '?' one.
// "CSSAsbShadow/*.CSS_Y_Current" selects the current of every CSS.

#include <string_view>

namespace leme {

bool globMatch(std::string_view pattern, std::string_view text);

}  // namespace leme
