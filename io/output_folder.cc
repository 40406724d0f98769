#include "io/output_folder.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace overtake::io {
namespace {

namespace fs = std::filesystem;

EntryKind KindOf(const std::string& name, const EntryClassifier& classify) {
  return IsTemporaryName(name) ? EntryKind::kOwned : classify(name);
}

}  // namespace

bool IsTemporaryName(const std::string& name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0 || at + 5 == name.size()) return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(at + 5), name.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

void CheckOutputFolder(const fs::path& dir, const EntryClassifier& classify, const std::string& owner) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) throw OutputFolderError(dir.string() + ": exists and is not a folder");
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (KindOf(name, classify) == EntryKind::kForeign) {
      throw OutputFolderError(dir.string() + ": holds " + name + ", which " + owner +
                              " does not write; expected a missing or empty folder or one " + owner +
                              " wrote before (nothing was written)");
    }
  }
}

void ClearOwnedEntries(const fs::path& dir, const EntryClassifier& classify) {
  if (!fs::is_directory(dir)) return;
  std::vector<fs::path> owned;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (KindOf(e.path().filename().string(), classify) == EntryKind::kOwned) owned.push_back(e.path());
  }
  for (const fs::path& p : owned) fs::remove_all(p);
}

void RemoveTemporaries(const fs::path& dir) {
  ClearOwnedEntries(dir, [](const std::string&) { return EntryKind::kKept; });
}

}  // namespace overtake::io
