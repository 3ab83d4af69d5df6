// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace deroa::geometry {

/// Numbers in messages, notes and documents, whatever the process locale says (always ".").

/// `v` with `significant` digits, the shortest form (printf's %g; what a stream prints by
/// default): 0.05, 1500, 1e+30.
std::string formatNumber(double v, int significant = 6);

/// `v` with `decimals` digits after the point (printf's %.Nf); −0 prints as 0.
std::string formatFixed(double v, int decimals);

/// `v` in exponent form with `decimals` after the point (printf's %.Ne): 4.42e-03.
std::string formatScientific(double v, int decimals);

/// A map coordinate [m] for messages: one decimal, or %g past 10¹² (no 300-digit numbers).
std::string formatCoordinate(double v);

}  // namespace deroa::geometry
