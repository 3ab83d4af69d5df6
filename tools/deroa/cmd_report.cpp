// SPDX-License-Identifier: MIT
// deroa report MISSION_DIR [--out report.html]
#include <filesystem>
#include <iostream>
#include <memory>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/report/mission_report.hpp"

#include "cli.hpp"
#include "output_folder.hpp"

namespace deroa::cli {

namespace {

struct ReportOptions {
  std::string mission_dir;
  std::string out;  ///< empty: MISSION_DIR/report.html
};

int writeReport(const ReportOptions& o) {
  const std::filesystem::path out = o.out.empty()
                                        ? std::filesystem::path(o.mission_dir) / "report.html"
                                        : std::filesystem::path(o.out);
  const report::MissionReport r = report::loadMissionReport(o.mission_dir);
  const auto output_lock = claimOutputFile(out, r.inputs);
  geometry::writeTextFile(out, report::reportHtml(r));
  std::cout << "wrote " << out.string() << " (" << r.images.size() << " pictures";
  if (r.history) {
    const std::size_t n = r.history->updates.size();
    std::cout << ", " << n << (n == 1 ? " update" : " updates");
  }
  std::cout << ")\n";
  return kOk;
}

}  // namespace

void addReportCommand(CLI::App& app, Dispatch& d) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write one self-contained HTML page of a mission folder: scenario, map and paths, one row "
      "per UAV, every metric beside its bound, the history of updates (printable on A4 "
      "landscape; no script, no network)");
  cmd->add_option("mission", o->mission_dir, "Mission folder written by deroa plan or deroa update")
      ->required();
  cmd->add_option("-o,--out", o->out, "HTML file to write; default: MISSION_DIR/report.html")
      ->check(nonEmptyPath());
  cmd->callback([&d, o] { d.run = [o] { return writeReport(*o); }; });
}

}  // namespace deroa::cli
