// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace deroa::geometry {

/// Throws InputError naming `path` unless it is, or links to, a regular file. Refused before
/// anything opens them: a missing path (`if_missing` replaces the "not found" text when given),
/// a dangling or looping symbolic link and any other path the system cannot resolve (with the
/// system's reason), a folder, and a device, FIFO or socket (/dev/zero would be read for ever,
/// a FIFO blocks the reader). `what` names what was expected there, e.g. "a YAML file".
void requireRegularFile(const std::filesystem::path& path, const std::string& what,
                        const std::string& if_missing = "");

/// As requireRegularFile, for a path that must be a folder.
void requireFolder(const std::filesystem::path& path, const std::string& what,
                   const std::string& if_missing = "");

/// Passes the bytes of a file that requireRegularFile accepts to `consume`, in order, a chunk at
/// a time. Throws InputError naming the file and the system's reason when it cannot be opened or
/// read.
void readInputFileChunks(const std::filesystem::path& path, const std::string& what,
                         const std::function<void(const char* data, std::size_t size)>& consume);

/// The whole of a file, read as readInputFileChunks does.
std::string readInputFile(const std::filesystem::path& path, const std::string& what);

}  // namespace deroa::geometry
