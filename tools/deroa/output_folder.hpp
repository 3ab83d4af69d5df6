// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "deroa/geometry/atomic_file.hpp"

namespace deroa::cli {

/// Checks an --out folder that a command replaces whole, before any work, and claims it for
/// the run (geometry::lockOutput). Refused: a path that is, or holds, one of the run's `inputs`;
/// an existing file or device where the folder should be; an existing non-empty folder that is
/// not a previous output of the same kind (it lacks `marker`, e.g. "manifest.json" for map
/// bundles), since anything else in it would be deleted; an output another run is writing.
/// Throws InputError naming the folder.
geometry::OutputLock claimOutputFolder(const std::filesystem::path& out, const std::string& marker,
                                       const std::string& kind,
                                       const std::vector<std::filesystem::path>& inputs);

/// The same for a folder a command only adds files to (deroa export): it may hold anything,
/// but must be a folder (or not exist yet) and not be written by another run.
geometry::OutputLock claimOutputFolder(const std::filesystem::path& out);

/// The same for an output that is one file (deroa report): refused when it is a folder, a
/// device or anything but a regular file, when it cannot be resolved, when it is one of the
/// run's `inputs`, or when another run is writing it.
geometry::OutputLock claimOutputFile(const std::filesystem::path& out,
                                     const std::vector<std::filesystem::path>& inputs);

}  // namespace deroa::cli
