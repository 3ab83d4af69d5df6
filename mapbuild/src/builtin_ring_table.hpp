// SPDX-License-Identifier: MIT
#pragma once

namespace deroa::mapbuild::detail {

/// The text of mapbuild/data/lost-person-distances.yaml, compiled in at configure time.
extern const char* const kBuiltinRingTableYaml;

}  // namespace deroa::mapbuild::detail
