// SPDX-License-Identifier: MIT
#include "yaml_node.hpp"

#include <charconv>
#include <cmath>
#include <set>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/yaml_checks.hpp"

namespace deroa::mapbuild::detail {

YamlNode YamlNode::load(const std::filesystem::path& file) {
  const YAML::Node root = geometry::loadYamlFile(file);
  if (!root.IsMap()) throw InputError(file.string(), "expected a YAML mapping at the top level");
  return YamlNode(root, file.string(), "");
}

YamlNode YamlNode::child(const std::string& key) const {
  requireMap();
  return YamlNode(node_[key], file_, path_.empty() ? key : path_ + "." + key);
}

void YamlNode::fail(const std::string& problem) const {
  std::string where = file_;
  const YAML::Mark mark = node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
  if (mark.line >= 0) {
    where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }
  throw InputError(where, (path_.empty() ? "" : "key '" + path_ + "': ") + problem);
}

void YamlNode::requireMap() const {
  if (!node_.IsMap()) fail("expected a mapping of keys");
}

void YamlNode::allowOnly(std::initializer_list<const char*> allowed) const {
  requireMap();
  const std::set<std::string> ok(allowed.begin(), allowed.end());
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (ok.count(key) == 0) {
      std::string list;
      for (const auto& k : ok) list += (list.empty() ? "" : ", ") + k;
      YamlNode(kv.first, file_, path_.empty() ? key : path_ + "." + key)
          .fail("unknown key (allowed here: " + list + ")");
    }
  }
}

double YamlNode::asNumber() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string s = node_.Scalar();
  double v = 0.0;
  // from_chars: locale-independent, and rejects trailing garbage.
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) fail("expected a number, found '" + s + "'");
  if (!std::isfinite(v)) fail("expected a finite number, found '" + s + "'");
  return v;
}

int YamlNode::asInteger() const {
  const double v = asNumber();
  if (v != std::floor(v) || std::abs(v) > 2e9) fail("expected an integer, found " + node_.Scalar());
  return static_cast<int>(v);
}

std::string YamlNode::asText() const {
  if (!node_.IsScalar()) fail("expected a text value");
  return node_.Scalar();
}

double YamlNode::number(const std::string& key, double fallback) const {
  return has(key) ? child(key).asNumber() : fallback;
}

std::optional<double> YamlNode::optionalNumber(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key).asNumber();
}

int YamlNode::integer(const std::string& key, int fallback) const {
  return has(key) ? child(key).asInteger() : fallback;
}

std::string YamlNode::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? child(key).asText() : fallback;
}

bool YamlNode::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YamlNode c = child(key);
  const std::string s = c.asText();
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  c.fail("expected true or false, found '" + s + "'");
}

}  // namespace deroa::mapbuild::detail
