// SPDX-License-Identifier: MIT
#include "deroa/geometry/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "deroa/geometry/error.hpp"

namespace deroa::geometry {

namespace fs = std::filesystem;

fs::path temporarySibling(const fs::path& target) {
  fs::path t = target;
  if (!t.has_filename()) t = t.parent_path();  // "dir/" → "dir"
  return t.parent_path() / (t.filename().string() + ".tmp-" + std::to_string(::getpid()));
}

void writeAtomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  const fs::path tmp = temporarySibling(target);
  std::error_code ec;
  fs::remove_all(tmp, ec);
  try {
    write(tmp);
    if (fs::is_directory(target) && fs::is_directory(tmp)) {
      // rename() cannot replace a non-empty directory: move the old one aside first.
      const fs::path old = tmp.string() + "-old";
      fs::remove_all(old, ec);
      fs::rename(target, old);
      fs::rename(tmp, target);
      fs::remove_all(old, ec);
    } else {
      fs::rename(tmp, target);
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

void writeTextFile(const fs::path& path, const std::string& text) {
  writeAtomically(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Error(path.string() + ": cannot write file");
  });
}

}  // namespace deroa::geometry
