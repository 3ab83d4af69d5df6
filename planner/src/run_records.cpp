// SPDX-License-Identifier: MIT
#include "deroa/planner/run_records.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/planner_registry.hpp"

namespace deroa::planner {

RunRecord recordOf(const RunSpec& spec, const MissionResult& r) {
  const Metrics& m = r.metrics;
  RunRecord o;
  o.spec = spec;
  o.coverage = m.coverage;
  o.coverage_working = m.coverage_working;
  o.high_prob_coverage = m.high_prob_coverage;
  o.high_prob_coverage_working = m.high_prob_coverage_working;
  o.discovery_probability = m.discovery_probability;
  o.discovery_probability_working = m.discovery_probability_working;
  o.coverage_swath_bound = m.coverage_bound;
  o.discovery_best_cells_bound = m.discovery_bound;
  o.targets_found = m.targets_found;
  o.targets_total = m.targets_total;
  o.faulty = m.faulty_count;
  for (const auto& u : r.uavs) {
    o.stopped_early += u.stopped_early ? 1 : 0;
  }
  o.turns_before = m.turns_before;
  o.turns_after = m.turns_after;
  o.path_length_km = m.path_length_m / 1000.0;
  o.reward_evaluations = m.timing.reward_evaluations;
  o.wall_s = m.timing.mission_ms / 1000.0;
  return o;
}

namespace {

/// One column of runs.csv: its header name and the field it holds. The one list the header,
/// the writer and the reader all follow.
using Field = std::variant<int*, std::int64_t*, std::uint64_t*, double*, std::string*>;
struct Column {
  const char* name;
  Field (*field)(RunRecord&);
  /// Older files end before this column; the field then keeps RunRecord's default.
  bool optional = false;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> list = {
      {"index", [](RunRecord& r) -> Field { return &r.spec.index; }},
      {"planner", [](RunRecord& r) -> Field { return &r.spec.planner; }},
      {"uav_count", [](RunRecord& r) -> Field { return &r.spec.uav_count; }},
      {"mission_min", [](RunRecord& r) -> Field { return &r.spec.time_min; }},
      {"run", [](RunRecord& r) -> Field { return &r.spec.run; }},
      {"seed", [](RunRecord& r) -> Field { return &r.spec.seed; }},
      {"coverage", [](RunRecord& r) -> Field { return &r.coverage; }},
      {"coverage_working", [](RunRecord& r) -> Field { return &r.coverage_working; }},
      {"high_prob_coverage", [](RunRecord& r) -> Field { return &r.high_prob_coverage; }},
      {"high_prob_coverage_working",
       [](RunRecord& r) -> Field { return &r.high_prob_coverage_working; }},
      {"discovery_probability", [](RunRecord& r) -> Field { return &r.discovery_probability; }},
      {"discovery_probability_working",
       [](RunRecord& r) -> Field { return &r.discovery_probability_working; }},
      {"coverage_swath_bound", [](RunRecord& r) -> Field { return &r.coverage_swath_bound; }},
      {"discovery_best_cells_bound",
       [](RunRecord& r) -> Field { return &r.discovery_best_cells_bound; }},
      {"targets_found", [](RunRecord& r) -> Field { return &r.targets_found; }},
      {"targets_total", [](RunRecord& r) -> Field { return &r.targets_total; }},
      {"faulty", [](RunRecord& r) -> Field { return &r.faulty; }},
      {"stopped_early", [](RunRecord& r) -> Field { return &r.stopped_early; }},
      {"turns_before", [](RunRecord& r) -> Field { return &r.turns_before; }},
      {"turns_after", [](RunRecord& r) -> Field { return &r.turns_after; }},
      {"path_length_km", [](RunRecord& r) -> Field { return &r.path_length_km; }},
      {"reward_evaluations", [](RunRecord& r) -> Field { return &r.reward_evaluations; }},
      {"wall_s", [](RunRecord& r) -> Field { return &r.wall_s; }},
      // Added after wall_s so that every earlier column keeps its position.
      {"bases", [](RunRecord& r) -> Field { return &r.spec.bases; }, true},
  };
  return list;
}

/// The header of the first `count` columns.
std::string header(std::size_t count) {
  std::string h;
  for (std::size_t i = 0; i < count; ++i)
    h += (h.empty() ? "" : ",") + std::string(columns()[i].name);
  return h;
}

/// How many columns a file with this header line has: all of them, or all but optional
/// trailing ones (a file of an older deroa); 0 when it is no runs.csv header.
std::size_t columnsOfHeader(const std::string& line) {
  for (std::size_t n = columns().size(); n > 0; --n) {
    if (line == header(n)) return n;
    if (!columns()[n - 1].optional) break;
  }
  return 0;
}

/// Numbers with 17 significant digits: they read back exactly.
std::string text(const Field& f) {
  struct Print {
    std::string operator()(const int* v) const { return std::to_string(*v); }
    std::string operator()(const std::int64_t* v) const { return std::to_string(*v); }
    std::string operator()(const std::uint64_t* v) const { return std::to_string(*v); }
    std::string operator()(const double* v) const {
      char b[64];
      std::snprintf(b, sizeof(b), "%.17g", *v);
      return b;
    }
    std::string operator()(const std::string* v) const { return *v; }
  };
  return std::visit(Print{}, f);
}

/// Reads `cell` into the field; throws std::logic_error (std::stoi and friends) when it is not
/// a number of the field's kind.
void parse(const Field& f, const std::string& cell) {
  struct Read {
    const std::string& cell;
    void operator()(int* v) const { *v = std::stoi(cell); }
    void operator()(std::int64_t* v) const { *v = std::stoll(cell); }
    void operator()(std::uint64_t* v) const { *v = std::stoull(cell); }
    void operator()(double* v) const { *v = std::stod(cell); }
    void operator()(std::string* v) const { *v = cell; }
  };
  std::visit(Read{cell}, f);
}

}  // namespace

std::string recordsToCsv(const std::vector<RunRecord>& records) {
  std::string s = header(columns().size()) + "\n";
  for (RunRecord r : records) {
    std::string line;
    for (const Column& c : columns()) line += (line.empty() ? "" : ",") + text(c.field(r));
    s += line + "\n";
  }
  return s;
}

std::vector<RunRecord> recordsFromCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::size_t count = 0;
  if (!std::getline(in, line) || (count = columnsOfHeader(line)) == 0) {
    throw InputError(source, "not a deroa experiment CSV (unexpected header line)");
  }
  std::vector<RunRecord> out;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) {
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) {
      f.push_back(cell);
    }
    const std::string where = source + ":" + std::to_string(line_no);
    if (f.size() != count) {
      throw InputError(where, "expected " + std::to_string(count) +
                                  " comma-separated fields, found " + std::to_string(f.size()));
    }
    RunRecord r;
    try {
      for (std::size_t i = 0; i < f.size(); ++i) parse(columns()[i].field(r), f[i]);
    } catch (const std::logic_error&) {
      throw InputError(where, "a field is not a number");
    }
    if (r.spec.bases < 1) {
      throw InputError(where, "bases must be >= 1, found " + std::to_string(r.spec.bases));
    }
    if (findPlanner(r.spec.planner) == nullptr) {
      throw InputError(where, "unknown planner '" + r.spec.planner + "'");
    }
    out.push_back(r);
  }
  return out;
}

std::vector<RunRecord> mergeRecords(std::vector<std::vector<RunRecord>> parts,
                                    const std::string& source) {
  std::vector<RunRecord> all;
  for (auto& p : parts) {
    all.insert(all.end(), p.begin(), p.end());
  }
  std::sort(all.begin(), all.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.spec.index < b.spec.index; });
  for (std::size_t i = 1; i < all.size(); ++i) {
    if (all[i].spec.index == all[i - 1].spec.index) {
      throw InputError(
          source, "run " + std::to_string(all[i].spec.index) + " appears in more than one shard");
    }
  }
  return all;
}

}  // namespace deroa::planner
