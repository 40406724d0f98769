// Drawing through gnuplot: each figure is a script next to its PNG (NAME.gp, NAME.dat),
// so that it can be edited and redrawn with `gnuplot NAME.gp`.
#pragma once

#include <filesystem>
#include <string>

namespace overtake::experiments {

// The terminal and output lines every figure starts with (pngcairo, 900x600).
std::string GnuplotHeader(const std::filesystem::path& png);
// A gnuplot double-quoted string literal.
std::string GnuplotString(const std::string& text);
// Writes `script` to `script_path` and runs gnuplot on it; false (with the reason in
// *why) when gnuplot is missing or fails.
bool RunGnuplot(const std::filesystem::path& script_path, const std::string& script, std::string* why);

}  // namespace overtake::experiments
