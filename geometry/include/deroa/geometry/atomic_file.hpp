// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace deroa::geometry {

/// A sibling path to write before renaming onto `target`: "<target>.tmp-<pid>".
std::filesystem::path temporarySibling(const std::filesystem::path& target);

/// Calls `write(tmp)` for a temporary sibling of `target`, then renames it onto `target`.
/// On any exception the temporary is removed and the previous `target` stays intact.
/// Works for files and for directories (a directory target is replaced whole).
void writeAtomically(const std::filesystem::path& target,
                     const std::function<void(const std::filesystem::path&)>& write);

/// Installs SIGINT/SIGTERM/SIGHUP handlers that delete the temporaries of writes in progress
/// and then end the process with the signal as before, so an interrupted run leaves the previous
/// output intact and no temporary behind. Called once by the CLI.
void removeTemporariesOnInterrupt();

/// Writes a whole text file atomically. Throws deroa::Error naming the file on failure.
void writeTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace deroa::geometry
