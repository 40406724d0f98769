// Atomic writes: the new content replaces the old one whole, and no temporary file is left,
// whether the write is committed or abandoned.
#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <stdexcept>

#include "tests/io/io_test_folder.h"

namespace overtake::io {
namespace {

TEST(AtomicWriteFile, ReplacesTheContentAndLeavesNoTempFile) {
  const TestFolder dir("replace");
  AtomicWriteFile(dir.path() / "m.json", "old, and longer than the new text\n");
  AtomicWriteFile(dir.path() / "m.json", "new\n");
  EXPECT_EQ(ReadFile(dir.path() / "m.json"), "new\n");
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"m.json"}));
}

TEST(AtomicFile, WritesBesideTheTargetAndRenamesOnCommit) {
  const TestFolder dir("commit");
  const auto target = dir.path() / "e.csv";
  EXPECT_EQ(TempPathFor(target), dir.path() / ("e.csv.tmp." + std::to_string(::getpid())));
  AtomicFile file(target);
  file.stream() << "a\n1\n";
  EXPECT_FALSE(std::filesystem::exists(target));  // nothing there until committed
  EXPECT_TRUE(std::filesystem::exists(TempPathFor(target)));
  file.Commit();
  EXPECT_EQ(ReadFile(target), "a\n1\n");
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"e.csv"}));
}

TEST(AtomicFile, UncommittedLeavesTheEarlierFileAndNoTempFile) {
  const TestFolder dir("abandon");
  AtomicWriteFile(dir.path() / "m.json", "old\n");
  {
    AtomicFile file(dir.path() / "m.json");
    file.stream() << "half a result";
  }  // destroyed without Commit: as when a run fails
  EXPECT_EQ(ReadFile(dir.path() / "m.json"), "old\n");
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"m.json"}));
}

TEST(AtomicFile, AFolderThatDoesNotExistIsAnErrorNamingTheFile) {
  const TestFolder dir("missing");
  try {
    AtomicWriteFile(dir.path() / "no" / "such" / "m.json", "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("m.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace overtake::io
