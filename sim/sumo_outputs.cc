#include "sim/sumo_outputs.h"

namespace overtake::sim {

std::string SumoOutputFileName(SumoOutput output) {
  for (const SumoOutputFile& f : kSumoOutputFiles)
    if (f.output == output) return f.file;
  return {};
}

std::vector<std::string> SumoOutputArguments(const std::vector<SumoOutput>& outputs,
                                             const std::filesystem::path& run_dir) {
  std::vector<std::string> args;
  for (const SumoOutputFile& f : kSumoOutputFiles)
    for (SumoOutput o : outputs)
      if (o == f.output) {
        args.push_back(f.option);
        args.push_back((run_dir / f.file).string());
        break;
      }
  return args;
}

}  // namespace overtake::sim
