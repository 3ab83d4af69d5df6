// SPDX-License-Identifier: MIT
#include "deroa/geometry/yaml_checks.hpp"

#include <map>
#include <set>

#include "deroa/geometry/error.hpp"

namespace deroa::geometry {

namespace {

void walk(const YAML::Node& node, const std::string& source, const std::string& path,
          std::set<int>& walked) {
  if (!node.IsMap() && !node.IsSequence()) return;
  if (!walked.insert(node.Mark().pos).second) return;
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      walk(node[i], source, path + "[" + std::to_string(i) + "]", walked);
    }
    return;
  }
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    const std::string key_path = path.empty() ? key : path + "." + key;
    if (kv.first.IsScalar()) {
      const auto [first, fresh] = seen.emplace(key, kv.first.Mark());
      if (!fresh) {
        const YAML::Mark m = kv.first.Mark();
        throw InputError(source + ":" + std::to_string(m.line + 1) + ":" +
                             std::to_string(m.column + 1),
                         "key '" + key_path + "' is given twice (first at line " +
                             std::to_string(first->second.line + 1) + ")");
      }
    }
    walk(kv.second, source, key_path, walked);
  }
}

}  // namespace

void rejectYamlDirectory(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string(), "is a directory, expected a YAML file");
  }
}

void rejectEmptyYamlDocument(const YAML::Node& root, const std::string& source) {
  if (!root || root.IsNull()) {
    throw InputError(source, "is empty: no YAML mapping in it (write the keys you mean; "
                             "'{}' takes every default)");
  }
}

void rejectDuplicateYamlKeys(const YAML::Node& root, const std::string& source) {
  std::set<int> walked;
  walk(root, source, "", walked);
}

}  // namespace deroa::geometry
