// SPDX-License-Identifier: MIT
#include "deroa/geometry/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "deroa/geometry/error.hpp"

#include "test_support.hpp"

namespace deroa::geometry {
namespace {

namespace fs = std::filesystem;

/// The message of the InputError that `check` throws, or "" when it throws none.
template <typename Check>
std::string messageOf(Check check) {
  try {
    check();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, ARegularFileAndALinkToOnePass) {
  test::TempDir dir;
  test::writeFile(dir / "a.yaml", "a: 1\n");
  fs::create_symlink("a.yaml", dir / "link.yaml");
  EXPECT_NO_THROW(requireRegularFile(dir / "a.yaml", "a YAML file"));
  EXPECT_NO_THROW(requireRegularFile(dir / "link.yaml", "a YAML file"));
  EXPECT_EQ(readInputFile(dir / "link.yaml", "a YAML file"), "a: 1\n");
  EXPECT_NO_THROW(requireFolder(dir.path(), "a folder"));
}

TEST(InputFile, EveryOtherKindIsRefusedNamingThePathAndWhy) {
  test::TempDir dir;
  const fs::path loop = dir / "loop";
  fs::create_symlink("loop", loop);
  fs::create_symlink("gone.tif", dir / "dangling");
  fs::create_directory(dir / "folder");
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0644), 0);
  const fs::path missing = dir / "missing.tif";
  const auto file = [](const fs::path& p) { return [p] { requireRegularFile(p, "a raster"); }; };
  EXPECT_EQ(messageOf(file(loop)),
            loop.string() + ": cannot be accessed (Too many levels of symbolic links)");
  EXPECT_EQ(
      messageOf(file(dir / "dangling")),
      (dir / "dangling").string() +
          ": is a symbolic link to 'gone.tif', which does not exist (No such file or directory)");
  EXPECT_EQ(messageOf(file(missing)), missing.string() + ": not found (No such file or directory)");
  EXPECT_EQ(messageOf([&] { requireRegularFile(missing, "a raster", "missing: rebuild it"); }),
            missing.string() + ": missing: rebuild it");
  EXPECT_EQ(messageOf(file(dir / "folder")),
            (dir / "folder").string() + ": is a directory, expected a raster");
  EXPECT_EQ(messageOf(file(dir / "pipe")),
            (dir / "pipe").string() + ": is a FIFO (named pipe), expected a raster");
  EXPECT_EQ(messageOf(file("/dev/zero")), "/dev/zero: is a character device, expected a raster");
  EXPECT_EQ(messageOf([&] { readInputFile("/dev/zero", "a YAML file"); }),
            "/dev/zero: is a character device, expected a YAML file");
  test::writeFile(dir / "file", "x");
  EXPECT_EQ(messageOf([&] { requireFolder(dir / "file", "a map bundle folder"); }),
            (dir / "file").string() + ": is a file, expected a map bundle folder");
  EXPECT_EQ(messageOf([&] { requireFolder(loop, "a map bundle folder"); }),
            loop.string() + ": cannot be accessed (Too many levels of symbolic links)");
}

}  // namespace
}  // namespace deroa::geometry
