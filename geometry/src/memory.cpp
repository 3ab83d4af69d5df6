// SPDX-License-Identifier: MIT
#include "deroa/geometry/memory.hpp"

#include <unistd.h>

namespace deroa::geometry {

double defaultMemoryBudgetBytes() {
  return 0.8 * static_cast<double>(sysconf(_SC_PHYS_PAGES)) *
         static_cast<double>(sysconf(_SC_PAGE_SIZE));
}

}  // namespace deroa::geometry
