// SPDX-License-Identifier: MIT
// Strict, message-friendly access to a YAML config: every error names file:line:col and the key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>

namespace deroa::mapbuild::detail {

class YamlNode {
 public:
  /// Parses a file; a syntax error throws InputError with the position.
  static YamlNode load(const std::filesystem::path& file);

  YamlNode(YAML::Node node, std::string file, std::string key_path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(key_path)) {}

  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  YamlNode child(const std::string& key) const;
  const YAML::Node& raw() const { return node_; }
  const std::string& keyPath() const { return path_; }

  /// Throws when the node is not a map or has a key outside `allowed`.
  void allowOnly(std::initializer_list<const char*> allowed) const;
  void requireMap() const;

  double number(const std::string& key, double fallback) const;
  std::optional<double> optionalNumber(const std::string& key) const;
  int integer(const std::string& key, int fallback) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  /// A sequence of exactly N numbers.
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key) const;

  double asNumber() const;
  int asInteger() const;
  std::string asText() const;

  /// Throws InputError "file:line:col: key 'a.b': problem".
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

template <std::size_t N>
std::array<double, N> YamlNode::numbers(const std::string& key) const {
  const YamlNode seq = child(key);
  if (!seq.isSequence() || seq.raw().size() != N) {
    seq.fail("expected a list of " + std::to_string(N) + " numbers");
  }
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = YamlNode(seq.raw()[i], file_, seq.keyPath() + "[" + std::to_string(i) + "]").asNumber();
  }
  return out;
}

}  // namespace deroa::mapbuild::detail
