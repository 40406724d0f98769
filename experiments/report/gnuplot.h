// Drawing through gnuplot: each figure is a PNG and an SVG with its script (NAME.gp, NAME.dat),
// so that it can be edited and redrawn with `gnuplot NAME.gp`.
#pragma once

#include <filesystem>
#include <string>

namespace overtake::experiments {

// The terminal and output lines every figure starts with (pngcairo, 900x600).
std::string GnuplotHeader(const std::filesystem::path& png);
// The lines that redraw the figure just plotted as an SVG beside its PNG (same size).
std::string GnuplotSvgCopy(const std::filesystem::path& svg);
// A gnuplot double-quoted string literal.
std::string GnuplotString(const std::string& text);
// Writes `script` to `script_path` and runs gnuplot on it; false (with the reason in
// *why) when gnuplot is missing or fails.
bool RunGnuplot(const std::filesystem::path& script_path, const std::string& script, std::string* why);

}  // namespace overtake::experiments
