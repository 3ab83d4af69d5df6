// SPDX-License-Identifier: MIT
#include "deroa/export/palette.hpp"

namespace deroa::exporter {

Rgb uavColour(int id) {
  // Tableau-like qualitative palette.
  static const Rgb palette[] = {{31, 119, 180}, {44, 160, 44},   {148, 103, 189}, {0, 0, 0},
                                {23, 190, 207}, {227, 119, 194}, {140, 86, 75},   {0, 0, 255},
                                {188, 189, 34}, {127, 127, 127}};
  return palette[((id - 1) % 10 + 10) % 10];
}

}  // namespace deroa::exporter
