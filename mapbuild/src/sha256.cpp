// SPDX-License-Identifier: MIT
// SHA-256 of a file, for the manifest's checksums (OpenSSL's libcrypto).
#include <array>
#include <cstdio>
#include <memory>

#include <openssl/evp.h>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/input_file.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

namespace deroa::mapbuild {

std::string sha256File(const std::filesystem::path& path) {
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(),
                                                                    EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) {
    throw Error("OpenSSL cannot set up SHA-256");
  }
  geometry::readInputFileChunks(path, "a file", [&](const char* data, std::size_t size) {
    EVP_DigestUpdate(ctx.get(), data, size);
  });
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  EVP_DigestFinal_ex(ctx.get(), digest.data(), &length);
  std::string hex;
  char byte[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

}  // namespace deroa::mapbuild
