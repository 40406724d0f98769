#include "experiments/report/gnuplot.h"

#include <cstdlib>

#include "io/atomic_file.h"

namespace overtake::experiments {

// Output paths are absolute: a figure's script changes gnuplot's folder (`cd`) to read its
// data, so a path relative to where the report runs would point elsewhere by the SVG copy.
std::string GnuplotHeader(const std::filesystem::path& png) {
  return "set terminal pngcairo size 900,600 noenhanced font \"sans,11\"\n"
         "set output " + GnuplotString(std::filesystem::absolute(png).string()) + "\n"
         "set grid\nset key below\n";
}

std::string GnuplotSvgCopy(const std::filesystem::path& svg) {
  return "set terminal svg size 900,600 noenhanced font \"sans,11\"\n"
         "set output " + GnuplotString(std::filesystem::absolute(svg).string()) + "\nreplot\nunset output\n";
}

std::string GnuplotString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";  // gnuplot reads \n in a double-quoted string as a line break
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

bool RunGnuplot(const std::filesystem::path& script_path, const std::string& script, std::string* why) {
  io::AtomicWriteFile(script_path, script);
  const std::string log = script_path.string() + ".log";
  const std::string cmd = "gnuplot '" + script_path.string() + "' > '" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0 && why != nullptr) *why = "gnuplot failed (exit " + std::to_string(rc) + "), see " + log;
  if (rc == 0) std::filesystem::remove(log);
  return rc == 0;
}

}  // namespace overtake::experiments
