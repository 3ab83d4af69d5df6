// SPDX-License-Identifier: MIT
#include "deroa/geometry/yaml_checks.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/input_file.hpp"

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
        throw InputError(
            source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1),
            "key '" + key_path + "' is given twice (first at line " +
                std::to_string(first->second.line + 1) + ")");
      }
    }
    walk(kv.second, source, key_path, walked);
  }
}

std::string position(const std::string& source, int line, int column) {
  return source + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1);
}

// The tab in the indentation of the last line up to `last_line` (0-based) that has one.
std::optional<std::pair<int, int>> indentingTab(const std::string& text, int last_line) {
  std::optional<std::pair<int, int>> found;
  int line = 0;
  for (std::size_t start = 0; start <= text.size() && line <= last_line; ++line) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::size_t indent_end = text.find_first_not_of(" \t", start);
    const std::size_t tab = text.find('\t', start);
    if (tab < std::min(end, indent_end)) found = {{line, static_cast<int>(tab - start)}};
    start = end + 1;
  }
  return found;
}

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    if (const auto tab = indentingTab(text, e.mark.line)) {
      throw InputError(position(source, tab->first, tab->second),
                       "a tab indents this line; YAML allows only spaces for indentation "
                       "(replace the tabs with spaces)");
    }
    throw InputError(position(source, e.mark.line, e.mark.column), "YAML syntax error: " + e.msg);
  }
  if (!root || root.IsNull()) {
    throw InputError(source,
                     "is empty: no YAML mapping in it (write the keys you mean; "
                     "'{}' takes every default)");
  }
  return root;
}

YAML::Node loadYamlFile(const std::filesystem::path& path) {
  return parseYaml(readInputFile(path, "a YAML file"), path.string());
}

void rejectDuplicateYamlKeys(const YAML::Node& root, const std::string& source) {
  std::set<int> walked;
  walk(root, source, "", walked);
}

}  // namespace deroa::geometry
