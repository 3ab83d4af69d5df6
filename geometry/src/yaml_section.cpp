// SPDX-License-Identifier: MIT
#include "deroa/geometry/yaml_section.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/geometry/yaml_checks.hpp"

namespace deroa::geometry {

namespace {

std::string where(const std::string& source, const YAML::Node& at) {
  const YAML::Mark m = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (m.line < 0) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

/// The whole of `text` as a T (from_chars: locale-independent, no trailing characters).
template <typename T>
std::optional<T> parsed(const std::string& text) {
  T v{};
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || stop != end) return std::nullopt;
  return v;
}

YamlSection topLevel(const YAML::Node& root, const std::string& source) {
  rejectDuplicateYamlKeys(root, source);
  if (!root.IsMap()) {
    throw InputError(source, "must be a YAML mapping of keys at the top level");
  }
  return YamlSection(root, source);
}

}  // namespace

YamlSection::YamlSection(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) fail("must be a mapping of keys");
}

YamlSection YamlSection::load(const std::filesystem::path& file) {
  return topLevel(loadYamlFile(file), file.string());
}

YamlSection YamlSection::parse(const std::string& text, const std::string& source) {
  return topLevel(parseYaml(text, source), source);
}

std::string YamlSection::keyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool YamlSection::has(const std::string& key) const {
  const YAML::Node n = get(key);
  return n && !n.IsNull();
}

YAML::Node YamlSection::get(const std::string& key) const {
  read_.insert(key);
  if (!node_ || !node_.IsMap()) return YAML::Node();
  return node_[key];
}

YamlSection YamlSection::child(const std::string& key) const {
  return YamlSection(get(key), source_, keyPath(key));
}

YamlSection YamlSection::item(const std::string& key, std::size_t i) const {
  return YamlSection(get(key)[i], source_, keyPath(key) + "[" + std::to_string(i) + "]");
}

std::optional<std::string> YamlSection::scalar(const std::string& key,
                                               const std::string& type) const {
  const YAML::Node n = get(key);
  if (!n || n.IsNull()) return std::nullopt;
  if (!n.IsScalar()) failKey(key, "must be " + type);
  return n.Scalar();
}

double YamlSection::numberAt(const YAML::Node& n, const std::string& key_path) const {
  if (!n.IsScalar()) failAt(n, key_path, "must be a number");
  const std::optional<double> v = parsed<double>(n.Scalar());
  if (!v) failAt(n, key_path, "must be a number, found '" + n.Scalar() + "'");
  if (!std::isfinite(*v))
    failAt(n, key_path, "must be a finite number, found '" + n.Scalar() + "'");
  return *v;
}

long long YamlSection::integerAt(const YAML::Node& n, const std::string& key_path) const {
  if (!n.IsScalar()) failAt(n, key_path, "must be an integer");
  const std::optional<long long> v = parsed<long long>(n.Scalar());
  if (!v) failAt(n, key_path, "must be an integer, found '" + n.Scalar() + "'");
  return *v;
}

std::string YamlSection::textAt(const YAML::Node& n, const std::string& key_path) const {
  if (!n.IsScalar()) failAt(n, key_path, "must be a text value");
  return n.Scalar();
}

std::vector<YAML::Node> YamlSection::list(const std::string& key, const std::string& of,
                                          bool non_empty) const {
  const YAML::Node n = get(key);
  std::vector<YAML::Node> out;
  if (!n || n.IsNull()) return out;
  if (!n.IsSequence() || (non_empty && n.size() == 0)) {
    failKey(key, std::string("must be a ") + (non_empty ? "non-empty " : "") + "list of " + of);
  }
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(n[i]);
  return out;
}

std::optional<double> YamlSection::number(const std::string& key, const NumberRange& r) const {
  const YAML::Node n = get(key);
  if (!n || n.IsNull()) return std::nullopt;
  const double v = numberAt(n, keyPath(key));
  if ((r.lo_open ? !(v > r.lo) : !(v >= r.lo)) || !(v <= r.hi)) {
    std::string range;
    if (std::isfinite(r.lo)) range = std::string(r.lo_open ? "> " : ">= ") + formatNumber(r.lo);
    if (std::isfinite(r.hi)) range += (range.empty() ? "<= " : " and <= ") + formatNumber(r.hi);
    failKey(key, "must be a number " + range + ", found " + formatNumber(v));
  }
  return v;
}

std::optional<long long> YamlSection::integer(const std::string& key, long long min,
                                              long long max) const {
  const auto text = scalar(key, "an integer");
  if (!text) return std::nullopt;
  const std::optional<long long> v = parsed<long long>(*text);
  if (!v) failKey(key, "must be an integer, found '" + *text + "'");
  if (*v < min || *v > max) {
    failKey(key, "must be an integer >= " + std::to_string(min) +
                     (max < 1000000000LL ? " and <= " + std::to_string(max) : "") + ", found " +
                     std::to_string(*v));
  }
  return v;
}

std::optional<std::uint64_t> YamlSection::unsignedInteger(const std::string& key) const {
  const auto text = scalar(key, "a non-negative integer");
  if (!text) return std::nullopt;
  const std::optional<std::uint64_t> v = parsed<std::uint64_t>(*text);
  if (!v) failKey(key, "must be a non-negative integer of up to 64 bits, found '" + *text + "'");
  return v;
}

std::optional<std::string> YamlSection::text(const std::string& key) const {
  return scalar(key, "a text value");
}

std::optional<bool> YamlSection::flag(const std::string& key) const {
  auto text = scalar(key, "true or false");
  if (!text) return std::nullopt;
  std::string s = *text;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  failKey(key, "must be true or false, found '" + *text + "'");
}

void YamlSection::read(const std::string& key, double& out, const NumberRange& range,
                       double scale) const {
  if (const auto v = number(key, range)) out = *v * scale;
}

void YamlSection::read(const std::string& key, int& out, long long min, long long max) const {
  if (const auto v = integer(key, min, max)) out = static_cast<int>(*v);
}

void YamlSection::read(const std::string& key, std::string& out) const {
  if (auto v = text(key)) out = std::move(*v);
}

void YamlSection::read(const std::string& key, bool& out) const {
  if (const auto v = flag(key)) out = *v;
}

void YamlSection::fail(const std::string& problem) const {
  throw InputError(where(source_, node_),
                   "key '" + (path_.empty() ? std::string("(top level)") : path_) + "' " + problem);
}

void YamlSection::failKey(const std::string& key, const std::string& problem) const {
  const YAML::Node n = node_ && node_.IsMap() ? node_[key] : YAML::Node();
  failAt(n && n.IsDefined() ? n : node_, keyPath(key), problem);
}

void YamlSection::failAt(const YAML::Node& at, const std::string& key_path,
                         const std::string& problem) const {
  throw InputError(where(source_, at), "key '" + key_path + "' " + problem);
}

void YamlSection::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "(a key that is not a name)";
    if (read_.count(key) != 0) continue;
    std::string expected;
    for (const auto& k : read_) expected += (expected.empty() ? "" : ", ") + k;
    failAt(kv.first, keyPath(key), "is unknown (expected one of: " + expected + ")");
  }
}

}  // namespace deroa::geometry
