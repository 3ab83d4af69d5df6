// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

namespace deroa::geometry {

/// Parses a YAML document. A syntax error throws InputError "<source>:line:col: YAML syntax
/// error: ..."; when a tab indents the failing line or one above it, the message names that tab
/// instead (YAML allows only spaces in indentation; yaml-cpp calls it "illegal map value"). An
/// empty document (no bytes, or only comments) throws too: loaders would take it for "every
/// default" without a word.
YAML::Node parseYaml(const std::string& text, const std::string& source);

/// Reads and parses a YAML file. Throws InputError when it is not a regular file (a folder would
/// open as a stream that reads nothing, which a loader would take for an empty file: every
/// default), cannot be read, or does not parse (as parseYaml).
YAML::Node loadYamlFile(const std::filesystem::path& path);

/// Throws InputError ("<source>:line:col", naming the key path and the first line) when a
/// mapping anywhere under `root` gives the same key twice: yaml-cpp keeps both entries and a
/// lookup returns the first, so the second would be ignored without a word. Collections reached
/// again through an alias (same position) are walked once.
void rejectDuplicateYamlKeys(const YAML::Node& root, const std::string& source);

}  // namespace deroa::geometry
