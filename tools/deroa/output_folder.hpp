// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace deroa::cli {

/// Refuses an --out folder that a command would wrongly replace, before any work: a folder that
/// is, or holds, one of the run's `inputs`, or an existing non-empty folder that is not a
/// previous output of the same kind (it lacks `marker`, e.g. "manifest.json" for map bundles).
/// Commands replace their output folder whole, so anything else in it would be deleted.
/// Throws InputError naming the folder.
void checkOutputFolder(const std::filesystem::path& out, const std::string& marker,
                       const std::string& kind, const std::vector<std::filesystem::path>& inputs);

}  // namespace deroa::cli
