// SPDX-License-Identifier: MIT
#include "output_folder.hpp"

#include <algorithm>

#include "deroa/geometry/error.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;

namespace {

/// Whether `path` is `folder` or lies below it (symbolic links and ".." resolved).
bool isWithin(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  const fs::path f = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi) {
    if (fi->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *fi) return false;
  }
  return true;
}

}  // namespace

void checkOutputFolder(const fs::path& out, const std::string& marker, const std::string& kind,
                       const std::vector<fs::path>& inputs) {
  for (const fs::path& input : inputs) {
    if (!input.empty() && isWithin(input, out)) {
      throw InputError(out.string(), "the output folder would replace " + input.string() +
                                         ", an input of this run; choose another --out");
    }
  }
  std::error_code ec;
  if (!fs::is_directory(out, ec) || fs::is_empty(out, ec)) return;
  if (!fs::exists(out / marker, ec)) {
    throw InputError(out.string(),
                     "exists and is not a " + kind + " (no " + marker + " in it); deroa replaces "
                     "its output folder whole, so choose a new folder or remove this one first");
  }
}

}  // namespace deroa::cli
