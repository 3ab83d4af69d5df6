// SPDX-License-Identifier: MIT
#include "deroa/geometry/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <stdexcept>

#include "test_support.hpp"

namespace deroa::geometry {
namespace {

namespace fs = std::filesystem;

TEST(AtomicFile, TemporarySiblingIsBesideTheTargetWithPid) {
  const fs::path target = "/some/dir/x.map";
  EXPECT_EQ(temporarySibling(target),
            fs::path("/some/dir/x.map.tmp-" + std::to_string(::getpid())));
  EXPECT_EQ(temporarySibling("/some/dir/x.map/"), temporarySibling(target));
}

TEST(AtomicFile, ThrowingWriterLeavesTheOldFileIntactAndNoTemporary) {
  test::TempDir dir;
  const auto target = dir / "data.txt";
  test::writeFile(target, "old content\n");
  EXPECT_THROW(writeAtomically(target,
                               [](const fs::path& tmp) {
                                 test::writeFile(tmp, "half-written");
                                 throw std::runtime_error("disk full");
                               }),
               std::runtime_error);
  EXPECT_EQ(test::readFile(target), "old content\n");
  EXPECT_TRUE(test::tmpSiblings(target).empty());
  EXPECT_EQ(test::entriesStartingWith(dir.path(), "").size(), 1u);
}

TEST(AtomicFile, ThrowingWriterCreatesNothingWhenThereWasNoTarget) {
  test::TempDir dir;
  const auto target = dir / "new.txt";
  EXPECT_THROW(writeAtomically(target,
                               [](const fs::path& tmp) {
                                 test::writeFile(tmp, "partial");
                                 throw std::runtime_error("stop");
                               }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(test::entriesStartingWith(dir.path(), "").empty());
}

TEST(AtomicFile, SuccessReplacesTheContent) {
  test::TempDir dir;
  const auto target = dir / "data.txt";
  test::writeFile(target, "old");
  fs::path seen;
  writeAtomically(target, [&](const fs::path& tmp) {
    seen = tmp;
    EXPECT_NE(tmp, target);
    EXPECT_EQ(tmp.parent_path(), target.parent_path());
    EXPECT_EQ(test::readFile(target), "old");  // untouched while writing
    test::writeFile(tmp, "new content");
  });
  EXPECT_EQ(test::readFile(target), "new content");
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_TRUE(test::tmpSiblings(target).empty());
}

TEST(AtomicFile, DirectoryTargetIsReplacedWhole) {
  test::TempDir dir;
  const auto target = dir / "region.map";
  fs::create_directory(target);
  test::writeFile(target / "a.txt", "a");
  test::writeFile(target / "b.txt", "b");
  writeAtomically(target, [](const fs::path& tmp) {
    fs::create_directory(tmp);
    test::writeFile(tmp / "c.txt", "c");
  });
  ASSERT_TRUE(fs::is_directory(target));
  EXPECT_FALSE(fs::exists(target / "a.txt"));
  EXPECT_FALSE(fs::exists(target / "b.txt"));
  EXPECT_EQ(test::readFile(target / "c.txt"), "c");
  // Nothing else beside it (no temporary, no moved-aside old folder).
  const auto entries = test::entriesStartingWith(dir.path(), "");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0], target);
}

TEST(AtomicFile, FailedDirectoryWriteKeepsTheOldDirectory) {
  test::TempDir dir;
  const auto target = dir / "region.map";
  fs::create_directory(target);
  test::writeFile(target / "a.txt", "a");
  EXPECT_THROW(writeAtomically(target,
                               [](const fs::path& tmp) {
                                 fs::create_directory(tmp);
                                 test::writeFile(tmp / "c.txt", "c");
                                 throw std::runtime_error("failed half way");
                               }),
               std::runtime_error);
  EXPECT_EQ(test::readFile(target / "a.txt"), "a");
  EXPECT_FALSE(fs::exists(target / "c.txt"));
  EXPECT_TRUE(test::tmpSiblings(target).empty());
}

TEST(AtomicFile, WriteTextFileWritesTheText) {
  test::TempDir dir;
  const auto target = dir / "m.json";
  writeTextFile(target, "{\"a\": 1}\n");
  EXPECT_EQ(test::readFile(target), "{\"a\": 1}\n");
  writeTextFile(target, "second");
  EXPECT_EQ(test::readFile(target), "second");
  EXPECT_TRUE(test::tmpSiblings(target).empty());
}

}  // namespace
}  // namespace deroa::geometry
