// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace deroa {

/// Base of every error deroa throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad user input: a file, a key or a value the user can fix. The message names the source
/// (file path, optionally with the YAML key) and says what was expected and what was found.
class InputError : public Error {
 public:
  InputError(const std::string& source, const std::string& problem)
      : Error(source.empty() ? problem : source + ": " + problem) {}
};

}  // namespace deroa
