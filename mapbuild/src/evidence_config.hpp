// SPDX-License-Identifier: MIT
// region.yaml's `history:` and `last_known:` sections (what is known about the target).
#pragma once

#include <filesystem>
#include <optional>

#include "deroa/geometry/yaml_section.hpp"
#include "deroa/mapbuild/config.hpp"

namespace deroa::mapbuild::detail {

HistoryConfig historyConfig(const geometry::YamlSection& root, const std::filesystem::path& base);
std::optional<LastKnownConfig> lastKnownConfig(const geometry::YamlSection& root,
                                               const std::filesystem::path& base);

}  // namespace deroa::mapbuild::detail
