// SPDX-License-Identifier: MIT
#include "output_folder.hpp"

#include "deroa/geometry/error.hpp"

namespace deroa::cli {

namespace fs = std::filesystem;

namespace {

/// `path` made absolute with symbolic links and ".." resolved; empty when it cannot be (a
/// link loop, a component that is not a folder).
fs::path resolved(const fs::path& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::path() : p;
}

/// Whether resolved `p` is resolved `folder` or lies below it.
bool isWithin(const fs::path& p, const fs::path& folder) {
  auto pi = p.begin();
  for (auto fi = folder.begin(); fi != folder.end(); ++fi, ++pi) {
    if (fi->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *fi) return false;
  }
  return true;
}

void requireFolderOrNothing(const fs::path& out) {
  std::error_code ec;
  const fs::file_status s = fs::status(out, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) {
    throw InputError(out.string(), "cannot use this output path (" + ec.message() + ")");
  }
  if (fs::exists(s) && !fs::is_directory(s)) {
    throw InputError(out.string(), "exists and is not a folder; choose a folder for --out");
  }
}

}  // namespace

geometry::OutputLock claimOutputFolder(const fs::path& out, const std::string& marker,
                                       const std::string& kind,
                                       const std::vector<fs::path>& inputs) {
  requireFolderOrNothing(out);
  const fs::path folder = resolved(out);
  if (folder.empty()) throw InputError(out.string(), "cannot resolve the output path");
  for (const fs::path& input : inputs) {
    const fs::path p = input.empty() ? fs::path() : resolved(input);
    if (!p.empty() && isWithin(p, folder)) {
      throw InputError(out.string(), "the output folder would replace " + input.string() +
                                         ", an input of this run; choose another --out");
    }
  }
  std::error_code ec;
  if (fs::is_directory(out, ec) && !fs::is_empty(out, ec) && !fs::exists(out / marker, ec)) {
    throw InputError(
        out.string(),
        "exists and is not a " + kind + " (no " + marker +
            " in it); deroa replaces "
            "its output folder whole, so choose a new folder or remove this one first");
  }
  return geometry::lockOutput(out);
}

geometry::OutputLock claimOutputFolder(const fs::path& out) {
  requireFolderOrNothing(out);
  return geometry::lockOutput(out);
}

geometry::OutputLock claimOutputFile(const fs::path& out, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  const fs::file_status s = fs::status(out, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) {
    throw InputError(out.string(), "cannot use this output path (" + ec.message() + ")");
  }
  if (fs::exists(s) && !fs::is_regular_file(s)) {
    throw InputError(out.string(),
                     fs::is_directory(s)
                         ? "is a folder; --out names the file to write"
                         : "exists and is not a regular file; choose a file for --out");
  }
  const fs::path file = resolved(out);
  if (file.empty()) throw InputError(out.string(), "cannot resolve the output path");
  for (const fs::path& input : inputs) {
    if (resolved(input) == file) {
      throw InputError(out.string(), "would replace " + input.string() +
                                         ", an input of this run; choose another --out");
    }
  }
  return geometry::lockOutput(out);
}

}  // namespace deroa::cli
