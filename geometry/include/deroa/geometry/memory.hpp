// SPDX-License-Identifier: MIT
#pragma once

namespace deroa::geometry {

/// The memory one command may plan to use when the user set no limit: 80 % of this machine's
/// physical memory, leaving room for the system and the libraries' own caches.
double defaultMemoryBudgetBytes();

}  // namespace deroa::geometry
