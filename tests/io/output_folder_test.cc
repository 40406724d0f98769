// Output folders: a folder with a foreign entry is refused before anything is touched; owned
// entries and temporaries (a killed writer's) are cleared, kept entries stay byte for byte.
#include "io/output_folder.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/io/io_test_folder.h"

namespace overtake::io {
namespace {

EntryKind RunLike(const std::string& name) {
  if (name == "metrics.json" || name == "network") return EntryKind::kOwned;
  if (name == "point.json") return EntryKind::kKept;
  return EntryKind::kForeign;
}

TEST(IsTemporaryName, IsAnAtomicFileTemporary) {
  EXPECT_TRUE(IsTemporaryName("trajectories.csv.tmp.12345"));
  EXPECT_FALSE(IsTemporaryName("trajectories.csv.tmp."));
  EXPECT_FALSE(IsTemporaryName("trajectories.csv.tmp.12a"));
  EXPECT_FALSE(IsTemporaryName(".tmp.12"));
  EXPECT_FALSE(IsTemporaryName("notes.txt"));
}

TEST(CheckOutputFolder, AcceptsAMissingAnEmptyAndAnOwnedFolder) {
  const TestFolder dir("check_ok");
  EXPECT_NO_THROW(CheckOutputFolder(dir.path() / "missing", RunLike, "overtake simulate"));
  EXPECT_NO_THROW(CheckOutputFolder(dir.path(), RunLike, "overtake simulate"));
  std::ofstream(dir.path() / "metrics.json") << "{}\n";
  std::ofstream(dir.path() / "point.json") << "{}\n";
  std::ofstream(dir.path() / "events.csv.tmp.77") << "half";
  EXPECT_NO_THROW(CheckOutputFolder(dir.path(), RunLike, "overtake simulate"));
}

TEST(CheckOutputFolder, RefusesAForeignEntryOrAFileNamingBoth) {
  const TestFolder dir("check_foreign");
  std::ofstream(dir.path() / "notes.txt") << "mine\n";
  try {
    CheckOutputFolder(dir.path(), RunLike, "overtake simulate");
    FAIL() << "a foreign file was accepted";
  } catch (const OutputFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("holds notes.txt, which overtake simulate does not write"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(CheckOutputFolder(dir.path() / "notes.txt", RunLike, "x"), OutputFolderError);
}

TEST(ClearOwnedEntries, RemovesOwnedEntriesAndTemporariesAndKeepsTheRest) {
  const TestFolder dir("clear");
  std::ofstream(dir.path() / "metrics.json") << "{}\n";
  std::filesystem::create_directories(dir.path() / "network");
  std::ofstream(dir.path() / "network" / "road.net.xml") << "<net/>\n";
  std::ofstream(dir.path() / "trajectories.csv.tmp.4242") << "half a row";
  std::ofstream(dir.path() / "point.json") << "{\"kept\": 1}\n";
  ClearOwnedEntries(dir.path(), RunLike);
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"point.json"}));
  EXPECT_EQ(ReadFile(dir.path() / "point.json"), "{\"kept\": 1}\n");
}

TEST(RemoveTemporaries, RemovesOnlyTemporaries) {
  const TestFolder dir("temporaries");
  std::ofstream(dir.path() / "sweep.json") << "{}\n";
  std::ofstream(dir.path() / "sweep.json.tmp.99") << "{";
  RemoveTemporaries(dir.path());
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"sweep.json"}));
}

}  // namespace
}  // namespace overtake::io
