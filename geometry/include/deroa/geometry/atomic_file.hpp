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

/// Writes a whole text file atomically. Throws deroa::Error naming the file on failure.
void writeTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace deroa::geometry
