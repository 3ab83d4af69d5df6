// SPDX-License-Identifier: MIT
// The sections of the report page (report_html.cpp assembles them).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "deroa/report/mission_report.hpp"

namespace deroa::report::detail {

/// The member of `j` at `path` ("coverage_eq8/fleet"); null when a step is missing.
const nlohmann::json* member(const nlohmann::json& j, std::string_view path);

/// The number at `path`; empty when it is missing or not a number.
std::optional<double> numberAt(const nlohmann::json& j, std::string_view path);

/// Every metric of metrics.json beside its bound, with what it is.
std::string metricsSection(const MissionReport& r);

}  // namespace deroa::report::detail
