// SPDX-License-Identifier: MIT
#include "deroa/export/formats.hpp"

#include <optional>
#include <stdexcept>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"

#include "format_text.hpp"

namespace deroa::exporter {

namespace fs = std::filesystem;

const std::vector<std::string>& exportFormatNames() {
  static const std::vector<std::string> names = {"plan", "wpl", "kml", "geojson", "gpx", "csv"};
  return names;
}

ExportFormat exportFormatFromName(const std::string& name) {
  const auto& names = exportFormatNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<ExportFormat>(i);
  }
  throw std::out_of_range("unknown export format '" + name + "'");
}

std::vector<ExportFile> renderFormat(const ExportMission& mission, ExportFormat format,
                                     const ExportOptions& options) {
  if (format == ExportFormat::Plan || format == ExportFormat::Wpl) {
    detail::requireAutopilotAltitudes(mission, options);
  }
  std::vector<ExportFile> files;
  // One file per sortie with fleet.return_to_base (each takes off and lands), else per UAV.
  auto perSortie = [&](const std::string& extension, auto write) {
    for (const auto& u : mission.uavs) {
      for (std::size_t s = 0; s < u.sorties.size(); ++s) {
        const std::string name =
            "uav-" + std::to_string(u.id) +
            (mission.return_to_base ? "-sortie-" + std::to_string(s + 1) : std::string());
        files.push_back({name + extension, write(mission, u, u.sorties[s], options)});
      }
    }
  };
  switch (format) {
    case ExportFormat::Plan:
      perSortie(".plan", detail::planFile);
      break;
    case ExportFormat::Wpl:
      perSortie(".waypoints", detail::wplFile);
      break;
    case ExportFormat::Kml:
      files.push_back({"mission.kml", detail::kmlFile(mission)});
      break;
    case ExportFormat::GeoJson:
      files.push_back({"mission.geojson", detail::geoJsonFile(mission)});
      break;
    case ExportFormat::Gpx:
      files.push_back({"mission.gpx", detail::gpxFile(mission)});
      break;
    case ExportFormat::Csv:
      files.push_back({"mission.csv", detail::csvFile(mission)});
      break;
  }
  return files;
}

void writeAllOrNothing(const fs::path& dir, const std::vector<ExportFile>& files) {
  std::error_code ec;
  fs::path created;  // the topmost folder this call creates, removed again on failure
  if (!fs::exists(dir, ec)) {
    for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      created = p;
      if (p == p.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    if (ec) {
      throw InputError(dir.string(), "cannot create the output folder (" + ec.message() + ")");
    }
  } else if (!fs::is_directory(dir, ec)) {
    throw InputError(dir.string(), "output location exists and is not a folder");
  }
  std::vector<fs::path> tmps;
  try {
    for (const ExportFile& f : files) {
      tmps.push_back(geometry::temporarySibling(dir / f.name));
      try {
        geometry::writeTextFile(tmps.back(), f.text);
      } catch (const Error& e) {  // name the file asked for, not its temporary
        std::string what = e.what();
        const std::string tmp = tmps.back().string();
        if (what.rfind(tmp, 0) == 0) what.replace(0, tmp.size(), (dir / f.name).string());
        throw Error(what);
      }
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
      fs::rename(tmps[i], dir / files[i].name, ec);
      if (ec) {
        throw InputError(dir.string(), "cannot write " + files[i].name + " (" + ec.message() + ")");
      }
    }
  } catch (...) {
    for (const auto& t : tmps) fs::remove(t, ec);
    if (!created.empty()) fs::remove_all(created, ec);
    throw;
  }
}

DefaultExports defaultPlanExports(const planner::MissionDocument& doc) {
  DefaultExports out;
  const ExportOptions options;
  std::optional<ExportMission> m;
  try {
    m = prepareExport(doc, options);
  } catch (const InputError& e) {
    out.problem = e.what();
    return out;
  }
  // GeoJSON needs no autopilot altitude frame: it stays when the .plan files cannot be made.
  for (const ExportFormat f : {ExportFormat::GeoJson, ExportFormat::Plan}) {
    try {
      auto files = renderFormat(*m, f, options);
      out.files.insert(out.files.end(), files.begin(), files.end());
    } catch (const InputError& e) {
      out.problem = e.what();
    }
  }
  return out;
}

}  // namespace deroa::exporter
