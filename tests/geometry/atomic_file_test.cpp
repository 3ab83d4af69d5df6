// SPDX-License-Identifier: MIT
#include "deroa/geometry/atomic_file.hpp"

#include <csignal>
#include <cstring>
#include <stdexcept>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "deroa/geometry/error.hpp"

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

namespace deroa::geometry {
namespace {

TEST(AtomicFile, ErrorsNameTheTargetNotTheTemporary) {
  test::TempDir dir;
  const auto target = dir / "out.map";
  try {
    writeAtomically(target, [](const fs::path& tmp) {
      throw InputError(tmp.string() + "/layers.tif", "cannot finish writing");
    });
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), target.string() + "/layers.tif: cannot finish writing");
  }
  EXPECT_TRUE(test::entriesStartingWith(dir.path(), "").empty());
}

// A file size limit (RLIMIT_FSIZE, SIGXFSZ ignored) makes write() fail with EFBIG, as a full disk
// fails with ENOSPC: writeTextFile must say so, name the file and leave nothing behind. Run in a
// child process so the limit does not reach the test runner.
TEST(AtomicFile, WriteTextFileReportsTheSystemReasonAndLeavesNothing) {
  test::TempDir dir;
  const auto target = dir / "big.txt";
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fds[0]);
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    std::string message = "no error";
    try {
      writeTextFile(target, std::string(100000, 'x'));
    } catch (const Error& e) {
      message = e.what();
    }
    (void)!::write(fds[1], message.data(), message.size());
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string message;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) message.append(buf, std::size_t(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_NE(message.find(target.string()), std::string::npos) << message;
  EXPECT_NE(message.find(std::strerror(EFBIG)), std::string::npos) << message;
  EXPECT_TRUE(test::entriesStartingWith(dir.path(), "").empty());
}

TEST(OutputLock, ASecondClaimIsRefusedNamingTheOwnerUntilTheFirstEnds) {
  test::TempDir dir;
  const fs::path out = dir / "mission";
  {
    const OutputLock first = lockOutput(out);
    EXPECT_TRUE(fs::exists(dir / "mission.lock"));
    try {
      lockOutput(out);
      FAIL() << "a second claim of the same output was granted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(out.string() + ": another deroa run (pid " + std::to_string(::getpid()) +
                          ") is writing this output"),
                std::string::npos)
          << what;
    }
    // The same folder spelt differently is the same output.
    EXPECT_THROW(lockOutput(dir / "." / "mission/"), InputError);
    EXPECT_NO_THROW(lockOutput(dir / "other")) << "other outputs beside it are free";
  }
  EXPECT_FALSE(fs::exists(dir / "mission.lock")) << "the lock file goes with the claim";
  EXPECT_NO_THROW(lockOutput(out));
}

TEST(OutputLock, MakesTheFoldersItGoesInAndRemovesThemWhenNothingWasWritten) {
  test::TempDir dir;
  {
    const OutputLock lock = lockOutput(dir / "a" / "b" / "out");
    EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
  }
  EXPECT_FALSE(fs::exists(dir / "a")) << "a failed run leaves no empty folders behind";
  {
    const OutputLock lock = lockOutput(dir / "a" / "b" / "out");
    fs::create_directory(dir / "a" / "b" / "out");
  }
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b" / "out")) << "a written output stays";
  EXPECT_FALSE(fs::exists(dir / "a" / "b" / "out.lock"));
}

TEST(OutputLock, APathUnderAFileIsRefusedWithTheSystemsReason) {
  test::TempDir dir;
  test::writeFile(dir / "a-file", "x");
  try {
    lockOutput(dir / "a-file" / "out");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::readFile(dir / "a-file"), "x");
}

}  // namespace
}  // namespace deroa::geometry
