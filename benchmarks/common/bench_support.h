// Small helpers shared by the benchmark executables: a folder's instance files, quantiles of
// per-instance times and comma-separated flag values.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace overtake::bench {

// The .json files of `dir`, sorted by name.
inline std::vector<std::filesystem::path> JsonFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The q-quantile of v (0 <= q <= 1) by linear interpolation between order statistics:
// x(lo) + (pos - lo) (x(lo+1) - x(lo)) with pos = q (n - 1), lo = floor(pos); 0 when empty.
// x(lo) by std::nth_element, x(lo+1) as the least value after it (a full sort here made GCC 12
// report a false -Wfree-nonheap-object once inlined into a caller).
inline double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const double pos = q * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  std::nth_element(v.begin(), v.begin() + lo, v.end());
  const double x_lo = v[lo];
  if (lo + 1 >= v.size()) return x_lo;
  const double x_hi = *std::min_element(v.begin() + lo + 1, v.end());
  return x_lo + (pos - lo) * (x_hi - x_lo);
}

// "a,b,,c" -> {"a", "b", "c"}.
inline std::vector<std::string> SplitCommaList(const std::string& list) {
  std::vector<std::string> out;
  for (std::size_t start = 0, end; start <= list.size(); start = end + 1) {
    end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    if (end > start) out.push_back(list.substr(start, end - start));
  }
  return out;
}

}  // namespace overtake::bench
