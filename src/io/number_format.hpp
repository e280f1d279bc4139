#pragma once
// Numbers as text for the files gts writes (CSV cells, YAML values, override strings): one
// implementation, std::to_chars, so every file prints a double the same way.
#include <string>

namespace gts {

// Shortest text that reads back to exactly `v` (std::to_chars), e.g. 0.003 → "0.003" (where
// %.17g prints 0.0030000000000000001). Non-finite values: "nan", "-nan", "inf", "-inf".
std::string format_shortest(double v);

// `v` rounded to `digits` significant digits, as printf's %.<digits>g would print it.
std::string format_significant(double v, int digits);

}  // namespace gts
