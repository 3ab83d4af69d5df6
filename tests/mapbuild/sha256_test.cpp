// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

std::string shaOf(const test::TempDir& dir, const std::string& bytes) {
  const auto path = dir / "msg.bin";
  test::writeFile(path, bytes);
  return sha256File(path);
}

TEST(Sha256File, FipsTestVectors) {
  test::TempDir dir;
  EXPECT_EQ(shaOf(dir, "abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(shaOf(dir, ""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(shaOf(dir, "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(shaOf(dir, std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256File, MissingFileIsAnInputErrorNamingItAndTheReason) {
  test::TempDir dir;
  const auto path = dir / "absent.bin";
  try {
    sha256File(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": not found (No such file or directory)");
  }
}

TEST(Sha256File, ADeviceIsRefusedInsteadOfReadForEver) {
  EXPECT_THROW(sha256File("/dev/zero"), InputError);
}

}  // namespace
}  // namespace deroa::mapbuild
