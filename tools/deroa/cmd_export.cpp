// SPDX-License-Identifier: MIT
// deroa export MISSION_DIR --format plan|wpl|kml|geojson|gpx|csv [--out DIR]
#include <iostream>
#include <memory>

#include "deroa/export/formats.hpp"
#include "deroa/export/mission_export.hpp"
#include "deroa/planner/mission_document.hpp"

#include "cli.hpp"
#include "output_folder.hpp"

namespace deroa::cli {

namespace {

using namespace exporter;  // NOLINT: the command is the export library's front end

struct ExportCommandOptions {
  std::string mission_dir;
  std::string format;
  std::string out;
  std::string firmware = "px4";
  std::string vehicle;  // empty: each UAV's from the mission
  std::string altitude_frame = "relative";
  ExportOptions exporter;
};

int exportMission(ExportCommandOptions o) {
  o.exporter.firmware = o.firmware == "ardupilot" ? Firmware::ArduPilot : Firmware::Px4;
  if (!o.vehicle.empty()) {
    o.exporter.vehicle = o.vehicle == "multirotor" ? planner::VehicleType::Multirotor
                                                   : planner::VehicleType::FixedWing;
  }
  o.exporter.altitude_frame =
      o.altitude_frame == "amsl" ? AltitudeFrame::Amsl : AltitudeFrame::RelativeToHome;
  const std::filesystem::path out = std::filesystem::path(o.out.empty() ? o.mission_dir : o.out);
  const auto output_lock = claimOutputFolder(out);
  const ExportMission mission =
      prepareExport(planner::loadMissionFolder(o.mission_dir), o.exporter);
  const std::vector<ExportFile> files =
      renderFormat(mission, exportFormatFromName(o.format), o.exporter);
  writeAllOrNothing(out, files);
  std::cout << clearanceSummary(mission);
  for (const auto& f : files) std::cout << "wrote " << (out / f.name).string() << "\n";
  return kOk;
}

}  // namespace

void addExportCommand(CLI::App& app, Dispatch& d) {
  auto o = std::make_shared<ExportCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Export a planned mission for QGroundControl/MAVLink, Google Earth, QGIS and GPS "
      "devices (every leg is checked against the obstacles first)");
  cmd->add_option("mission", o->mission_dir, "Mission folder written by deroa plan")->required();
  cmd->add_option("-f,--format", o->format,
                  "plan: one QGroundControl .plan per UAV (per sortie with "
                  "fleet.return_to_base); wpl: one QGC WPL 110 .waypoints likewise; kml, geojson, "
                  "gpx, csv: one file for the fleet")
      ->required()
      ->check(CLI::IsMember(exportFormatNames()));
  cmd->add_option("-o,--out", o->out,
                  "Output folder (created if missing); default: the mission folder")
      ->check(nonEmptyPath());
  cmd->add_option("--margin-m", o->exporter.margin_m,
                  "Safety margin [m]: obstacles (already grown by the map's no_fly buffer_m) are "
                  "grown by this much more before every leg is checked")
      ->capture_default_str()
      ->check(finiteIn(0.0, 1e6));
  cmd->add_option("--firmware", o->firmware,
                  "Autopilot of .plan files: px4 (firmwareType 12) or ardupilot (3)")
      ->capture_default_str()
      ->check(CLI::IsMember({"px4", "ardupilot"}));
  cmd->add_option("--vehicle", o->vehicle,
                  "Vehicle of every UAV's .plan/.waypoints files: fixed-wing (vehicleType 1, "
                  "take-off pitch 15 deg, lands after DO_LAND_START) or multirotor (vehicleType "
                  "2); default: each UAV's vehicle from the mission (its group's, or "
                  "fleet.vehicle), fixed-wing where the mission names none")
      ->check(CLI::IsMember({"fixed-wing", "multirotor"}));
  cmd->add_option("--altitude-frame", o->altitude_frame,
                  "Altitudes of .plan/.waypoints items: relative (above each UAV's take-off "
                  "point, MAV_FRAME_GLOBAL_RELATIVE_ALT) or amsl (MAV_FRAME_GLOBAL)")
      ->capture_default_str()
      ->check(CLI::IsMember({"relative", "amsl"}));
  cmd->add_option("--home-alt-m", o->exporter.home_altitude_amsl_m,
                  "Take-off altitude above mean sea level [m] for every UAV; default: the map's "
                  "DEM at each UAV's start (needed without a DEM for AMSL missions or "
                  "--altitude-frame amsl)")
      ->check(finiteIn(-1000.0, 10000.0));
  cmd->callback([&d, o] { d.run = [o] { return exportMission(*o); }; });
}

}  // namespace deroa::cli
