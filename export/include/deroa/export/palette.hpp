// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace deroa::exporter {

/// An sRGB colour, 8 bits a channel.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

/// The colour of UAV `id` (1-based; any int) in every picture and export: a qualitative palette
/// of 10 colours, distinct on the yellow-red prior ramp.
Rgb uavColour(int id);

}  // namespace deroa::exporter
