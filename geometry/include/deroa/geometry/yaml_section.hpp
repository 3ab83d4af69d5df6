// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace deroa::geometry {

/// The values a number may take: lo ≤ v (lo < v when lo_open) and v ≤ hi.
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
};

/// Strict reading of one YAML mapping of a config file — region.yaml, mission.yaml and
/// experiment.yaml all read through it. Values are read by key with their type and range; the
/// keys read are remembered, and finish() refuses every other key of the mapping. Every error is
/// one InputError at "<file>:<line>:<col>" naming the key path, worded the same for all files:
///   key 'fleet.count' must be an integer >= 1, found 0
///   key 'fleet.wings' is unknown (expected one of: altitude_m, count, ...)
///   key 'fleet' must be a mapping of keys
/// A section that is absent or null reads as empty: every read gives nothing (the default).
class YamlSection {
 public:
  /// @throws InputError when `node` is present and not a mapping.
  YamlSection(YAML::Node node, std::string source, std::string path = "");

  /// A whole config file or text (geometry::loadYamlFile / parseYaml): keys given twice
  /// refused, the top level a mapping. `what` names the file's content for the last message,
  /// e.g. "a mapping of sections".
  static YamlSection load(const std::filesystem::path& file);
  static YamlSection parse(const std::string& text, const std::string& source);

  const std::string& source() const { return source_; }
  const YAML::Node& node() const { return node_; }
  /// This section's key path ("fleet"; "" at the top level).
  const std::string& path() const { return path_; }
  /// "fleet.count" for key "count" of section "fleet".
  std::string keyPath(const std::string& key) const;

  /// Whether `key` is given (and not null). The key counts as read.
  bool has(const std::string& key) const;
  /// The node under `key` (null when absent). The key counts as read.
  YAML::Node get(const std::string& key) const;
  /// The mapping under `key` (empty when absent).
  YamlSection child(const std::string& key) const;
  /// Element `i` of the list under `key`, as a mapping ("key[i]").
  YamlSection item(const std::string& key, std::size_t i) const;

  /// A finite number in `range`, or nothing when absent. Written in decimal or exponent form.
  std::optional<double> number(const std::string& key, const NumberRange& range = {}) const;
  /// A whole number in [min, max] (written without a fraction), or nothing when absent.
  std::optional<long long> integer(const std::string& key, long long min = -1000000000LL,
                                   long long max = 1000000000LL) const;
  /// A non-negative whole number of up to 64 bits (seeds), or nothing when absent.
  std::optional<std::uint64_t> unsignedInteger(const std::string& key) const;
  std::optional<std::string> text(const std::string& key) const;
  /// true/false (also yes/no, on/off), or nothing when absent.
  std::optional<bool> flag(const std::string& key) const;
  /// The elements of the list under `key` (empty when absent), refused when it is not a list
  /// or has none and `non_empty`; each element then reads with numberAt / integerAt / textAt,
  /// its key path "key[i]".
  std::vector<YAML::Node> list(const std::string& key, const std::string& of,
                               bool non_empty = true) const;
  double numberAt(const YAML::Node& n, const std::string& key_path) const;
  long long integerAt(const YAML::Node& n, const std::string& key_path) const;
  std::string textAt(const YAML::Node& n, const std::string& key_path) const;

  /// A list of exactly N numbers, or nothing when absent.
  template <std::size_t N>
  std::optional<std::array<double, N>> numbers(const std::string& key) const;

  /// The same reads into a field that keeps its default when the key is absent; a number is
  /// stored times `scale` (e.g. km/h in the file, m/s in the field).
  void read(const std::string& key, double& out, const NumberRange& range = {},
            double scale = 1.0) const;
  void read(const std::string& key, int& out, long long min = -1000000000LL,
            long long max = 1000000000LL) const;
  void read(const std::string& key, std::string& out) const;
  void read(const std::string& key, bool& out) const;

  /// "key '<this section>' <problem>" at the section.
  [[noreturn]] void fail(const std::string& problem) const;
  /// "key '<section.key>' <problem>" at the key's node (the section when absent).
  [[noreturn]] void failKey(const std::string& key, const std::string& problem) const;
  /// "key '<key_path>' <problem>" at `at`.
  [[noreturn]] void failAt(const YAML::Node& at, const std::string& key_path,
                           const std::string& problem) const;

  /// Refuses every key of the mapping that no read asked for, naming the ones that may be given.
  void finish() const;

 private:
  /// A scalar under `key` as text (nothing when absent); fails when it is a list or mapping.
  std::optional<std::string> scalar(const std::string& key, const std::string& type) const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
  mutable std::set<std::string> read_;
};

template <std::size_t N>
std::optional<std::array<double, N>> YamlSection::numbers(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n || n.IsNull()) return std::nullopt;
  if (!n.IsSequence() || n.size() != N) {
    failKey(key, "must be a list of " + std::to_string(N) + " numbers");
  }
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = numberAt(n[i], keyPath(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

}  // namespace deroa::geometry
