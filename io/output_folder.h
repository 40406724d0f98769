// Output folders that a command owns. Before it writes, a command checks that its folder
// holds nothing but what an earlier run of the same command wrote (so that no other file is
// ever overwritten), then clears those entries (so that a rerun never mixes old and new
// files). AtomicFile temporaries (`<name>.tmp.<pid>`, left by a killed writer) always belong
// to the folder's owner and are cleared with it.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace overtake::io {

// A usage error: the output folder is a file, or holds entries its command does not write.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class EntryKind {
  kForeign,  // not the command's: the folder is refused
  kOwned,    // written by an earlier run of the command: cleared before it writes again
  kKept,     // tolerated and left as it is (e.g. a sweep's point.json in a run folder)
};

// Says what an entry of the folder (a file or folder name, no path) is.
using EntryClassifier = std::function<EntryKind(const std::string& name)>;

// "<name>.tmp.<digits>", an AtomicFile temporary (TempPathFor).
bool IsTemporaryName(const std::string& name);

// Throws OutputFolderError when `dir` exists and is not a folder, or holds an entry that
// `classify` calls foreign (temporaries never are), naming the entry and `owner`, e.g.
// "out/run: holds notes.txt, which overtake simulate does not write; expected a missing or
// empty folder or an earlier run's". A missing `dir` is fine.
void CheckOutputFolder(const std::filesystem::path& dir, const EntryClassifier& classify, const std::string& owner);

// Removes every owned entry and temporary of `dir` (folders with their contents); nothing
// when `dir` does not exist. Call after CheckOutputFolder.
void ClearOwnedEntries(const std::filesystem::path& dir, const EntryClassifier& classify);

// Removes the temporaries directly in `dir` (not in its subfolders).
void RemoveTemporaries(const std::filesystem::path& dir);

}  // namespace overtake::io
