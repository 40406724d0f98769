// Numbers as text that reads back as the same double, for every file the toolkit writes
// by hand (CSV cells, TOML values of sweep points, gnuplot data).
#pragma once

#include <string>

namespace overtake::io {

// The fewest significant digits that read back (std::from_chars, strtod) as exactly `x`
// (std::to_chars' shortest round trip), in fixed notation when 1e-4 <= |x| < 1e15 and
// when x = 0, else in scientific notation with a two-digit-or-more exponent, as printf
// writes it: 1 -> "1", 0.1 -> "0.1", 123456789 -> "123456789" (integers below 1e15 never
// get an exponent), 1e-7 -> "1e-07", 2.5e20 -> "2.5e+20"; "inf", "-inf", "nan".
// A number with at most 15 significant digits gets the text of printf's %.15g.
std::string NumberText(double x);

}  // namespace overtake::io
