// SPDX-License-Identifier: MIT
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace deroa::geometry {

/// Throws InputError when `path` is a directory: it opens as a stream that reads nothing, which
/// a loader would take for an empty file (every default).
void rejectYamlDirectory(const std::filesystem::path& path);

/// Throws InputError naming `source` when the document is empty (a zero-byte file, or only
/// comments): loaders would otherwise take it for "every default" without a word.
void rejectEmptyYamlDocument(const YAML::Node& root, const std::string& source);

/// Throws InputError ("<source>:line:col", naming the key path and the first line) when a
/// mapping anywhere under `root` gives the same key twice: yaml-cpp keeps both entries and a
/// lookup returns the first, so the second would be ignored without a word. Collections reached
/// again through an alias (same position) are walked once.
void rejectDuplicateYamlKeys(const YAML::Node& root, const std::string& source);

}  // namespace deroa::geometry
