// Figures whose script changes gnuplot's folder (to read their data) still land where asked,
// also when the report folder is given relative to the working directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "experiments/report/gnuplot.h"
#include "io/atomic_file.h"
#include "tests/support/temp_files.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

TEST(Gnuplot, PngAndSvgLandInARelativeFolderAfterTheScriptChangesFolder) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path root = test_support::ScratchFolder("experiments_unit") / "gnuplot-relative";
  fs::create_directories(root);
  const fs::path before = fs::current_path();
  fs::current_path(root);
  fs::create_directories("report");
  io::AtomicWriteFile("report/line.dat", "0 0\n1 1\n");
  const std::string script = GnuplotHeader("report/line.png") + "cd " + GnuplotString("report") +
                             "\nplot \"line.dat\" using 1:2 with lines\n" + GnuplotSvgCopy("report/line.svg");
  std::string why;
  const bool ran = RunGnuplot("report/line.gp", script, &why);
  const bool png = fs::exists("report/line.png"), svg = fs::exists("report/line.svg");
  fs::current_path(before);
  EXPECT_TRUE(ran) << why;
  EXPECT_TRUE(png);
  EXPECT_TRUE(svg);
}

}  // namespace
}  // namespace overtake::experiments
