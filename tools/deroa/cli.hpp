// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace deroa::cli {

/// Exit codes (also in --help and the README).
enum ExitCode : int { kOk = 0, kFailed = 1, kUsage = 2, kInternal = 3 };

/// What the chosen subcommand will run once parsing succeeded.
struct Dispatch {
  std::function<int()> run;
  bool quiet = false;
};

void addMapCommands(CLI::App& app, Dispatch& dispatch);
void addPlanCommand(CLI::App& app, Dispatch& dispatch);
void addExportCommand(CLI::App& app, Dispatch& dispatch);
void addExperimentCommand(CLI::App& app, Dispatch& dispatch);
void addUpdateCommand(CLI::App& app, Dispatch& dispatch);
void addFlyCommand(CLI::App& app, Dispatch& dispatch);
void addReportCommand(CLI::App& app, Dispatch& dispatch);

/// A number in [lo, hi]: unlike CLI::Range, it refuses NaN (every comparison with NaN is false).
CLI::Validator finiteIn(double lo, double hi);

/// A decimal integer in [lo, hi]: digits only (no sign, no spaces, no 0x/octal forms, which
/// CLI11's own conversion would accept, and no wrap-around: "-1" and 2^64 are refused). The
/// value is rewritten without leading zeros, so CLI11 reads it as decimal: add it with
/// `transform()` (`check()` would not pass the rewritten value on).
CLI::Validator decimalIn(std::uint64_t lo, std::uint64_t hi);

/// A path that is not the empty string ("--out ''" would otherwise mean the current folder).
CLI::Validator nonEmptyPath();

/// `text` as a count of 1 to 8 decimal digits (no sign, no spaces); nullopt otherwise. For
/// options with several numbers in one value (--shard i/n, --show-visibility N:S).
std::optional<int> parseCount(const std::string& text);

/// Progress of long work on stderr, one line rewritten in place: "deroa: <what> [####....]
/// <detail>" for `done` of `total`; the line ends when done reaches total. Only when stderr is a
/// terminal and not --quiet.
void progress(const Dispatch& dispatch, const std::string& what, double done, double total,
              const std::string& detail);

/// Parses, runs the subcommand and turns every error into one stderr line and an exit code.
int run(int argc, char** argv);

}  // namespace deroa::cli
