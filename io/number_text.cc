#include "io/number_text.h"

#include <charconv>
#include <cmath>

namespace overtake::io {

std::string NumberText(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  const double magnitude = std::fabs(x);
  const bool fixed = magnitude == 0 || (magnitude >= 1e-4 && magnitude < 1e15);
  // Fixed notation below 1e15 needs at most 15 integer digits plus 17 significant ones after
  // the point for the smallest magnitudes (1e-4: "0.000" and 17 digits); 64 bytes hold both forms.
  char buf[64];
  const auto result =
      std::to_chars(buf, buf + sizeof buf, x, fixed ? std::chars_format::fixed : std::chars_format::scientific);
  return std::string(buf, result.ptr);
}

}  // namespace overtake::io
