// SPDX-License-Identifier: MIT
#include "cli.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"

namespace deroa::cli {

namespace {
constexpr const char* kExitCodes =
    "Exit codes: 0 ok, 1 bad input or failed run, 2 usage error, 3 internal error.";
}

CLI::Validator finiteIn(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  return CLI::Validator(
      [lo, hi, range = range.str()](std::string& v) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        const bool ok = end != v.c_str() && *end == '\0' && std::isfinite(x) && x >= lo && x <= hi;
        return ok ? std::string() : "expected a number in " + range + ", found " + v;
      },
      "NUMBER in " + range.str());
}

CLI::Validator decimalIn(std::uint64_t lo, std::uint64_t hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& v) {
        std::uint64_t x = 0;
        const char* end = v.data() + v.size();
        const auto [stop, ec] = std::from_chars(v.data(), end, x);  // digits only, no overflow
        if (v.empty() || v.front() == '+' || ec != std::errc() || stop != end || x < lo || x > hi) {
          return "expected a decimal integer in " + range + ", found '" + v + "'";
        }
        v = std::to_string(x);  // "010" stays ten, not CLI11's octal eight
        return std::string();
      },
      "INTEGER in " + range);
}

CLI::Validator nonEmptyPath() {
  return CLI::Validator(
      [](std::string& v) {
        return v.empty() ? std::string("expected a path, found ''") : std::string();
      },
      "PATH");
}

std::optional<int> parseCount(const std::string& text) {
  if (text.empty() || text.size() > 8 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  return std::stoi(text);
}

void progress(const Dispatch& dispatch, const std::string& what, double done, double total,
              const std::string& detail) {
  if (dispatch.quiet || !::isatty(STDERR_FILENO)) return;
  constexpr int kWidth = 30;
  const bool finished = done >= total;
  const int filled =
      finished ? kWidth : static_cast<int>(std::clamp(done / total, 0.0, 1.0) * kWidth);
  // "\x1b[K" clears what a longer detail left on the line.
  std::cerr << "\rderoa: " << what << " [" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << detail
            << "\x1b[K" << (finished ? "\n" : "") << std::flush;
}

int run(int argc, char** argv) {
  CLI::App app{"deroa — prior maps and cooperative multi-UAV search plans (DEROA)", "deroa"};
  app.footer(kExitCodes);
  app.set_version_flag("--version", "deroa 0.1.0");
  app.require_subcommand(1);
  Dispatch dispatch;
  app.add_flag("-q,--quiet", dispatch.quiet, "Print no progress");
  addMapCommands(app, dispatch);
  addPlanCommand(app, dispatch);
  addExportCommand(app, dispatch);
  addUpdateCommand(app, dispatch);
  addFlyCommand(app, dispatch);
  addReportCommand(app, dispatch);
  addExperimentCommand(app, dispatch);
  geometry::removeTemporariesOnInterrupt();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  }
  try {
    return dispatch.run ? dispatch.run() : kUsage;
  } catch (const deroa::Error& e) {
    std::cerr << "deroa: error: " << e.what() << "\n";
    return kFailed;
  } catch (const std::exception& e) {
    std::cerr << "deroa: internal error: " << e.what() << "\n";
    return kInternal;
  }
}

}  // namespace deroa::cli
