#include "io/number_format.hpp"

#include <charconv>
#include <stdexcept>

namespace gts {

std::string format_shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string format_significant(double v, int digits) {
  if (digits < 1 || digits > 17)
    throw std::invalid_argument("format_significant: digits must be in [1, 17]");
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  return std::string(buf, r.ptr);
}

}  // namespace gts
