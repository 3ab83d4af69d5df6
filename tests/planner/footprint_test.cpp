// SPDX-License-Identifier: MIT
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "deroa/planner/sensor.hpp"

namespace deroa::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Independent reference: rotate the offset by the heading angle (0 = north, clockwise) with
/// sin/cos, not the tables' unit vectors, and test the ellipse equation.
std::set<Offset> bruteFootprint(double a, double b, double cell, int heading) {
  std::set<Offset> out{{0, 0}};
  const double phi = heading * kPi / 4.0;
  const double ux = std::sin(phi);  // east component of the heading
  const double uy = std::cos(phi);  // north component
  const int reach = static_cast<int>(a / cell) + 3;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const double x = dc * cell;
      const double y = -dr * cell;
      const double along = x * ux + y * uy;
      const double across = x * uy - y * ux;
      if (a > 0 && b > 0 && along * along / (a * a) + across * across / (b * b) <= 1.0 + 1e-9) {
        out.insert({dr, dc});
      }
    }
  }
  return out;
}

/// Every leading edge of `t` against the naive set difference of brute-force footprints.
void checkLeadingEdges(const FootprintShape& s, double cell, const FootprintTables& t) {
  for (int h = 0; h < kHeadingCount; ++h) {
    for (const Turn turn : t.turns()) {
      const int h2 = turnedHeading(h, turn);
      const int mr = kHeadingDRow[h2];
      const int mc = kHeadingDCol[h2];
      // Reference in absolute coordinates: old cell at (0,0), new cell at (mr, mc).
      std::set<Offset> before;
      for (const Offset o : bruteFootprint(s.semi_major_m, s.semi_minor_m, cell, h)) {
        before.insert(o);
      }
      std::set<Offset> expected;
      for (const Offset o : bruteFootprint(s.semi_major_m, s.semi_minor_m, cell, h2)) {
        if (before.count({o.drow + mr, o.dcol + mc}) == 0) {
          expected.insert(o);
        }
      }
      const auto& lead = t.leadingEdge(h, turn);
      EXPECT_EQ(std::set<Offset>(lead.begin(), lead.end()), expected)
          << "heading " << h << " turn " << turn << " max turn " << t.turns().maxTurnDeg();
      EXPECT_LE(static_cast<int>(lead.size()), t.maxLeadingEdge());
    }
  }
}

TEST(PlannerFootprint, TablesMatchBruteForceForRadiiTiltsAndHeadings) {
  const double cell = 1000.0;
  struct Case {
    double h, theta, alpha;
  };
  const Case cases[] = {{5000, 45, 0},  {5000, 45, 10}, {3000, 30, 25}, {1000, 20, 0},
                        {2000, 40, 30}, {800, 10, 5},   {5000, 5, 0},   {4000, 35, -15}};
  for (const auto& c : cases) {
    const FootprintShape s = footprintFromOptics(c.h, c.theta, c.alpha);
    EXPECT_NEAR(s.semi_minor_m, c.h * std::tan(c.theta * kPi / 180), 1e-9);
    EXPECT_NEAR(s.semi_major_m, c.h * std::tan((c.theta + std::abs(c.alpha)) * kPi / 180), 1e-9);
    const FootprintTables t(s, cell);
    for (int h = 0; h < kHeadingCount; ++h) {
      const auto& f = t.footprint(h);
      const std::set<Offset> got(f.begin(), f.end());
      EXPECT_EQ(got.size(), f.size()) << "duplicate offsets";
      EXPECT_EQ(got, bruteFootprint(s.semi_major_m, s.semi_minor_m, cell, h))
          << "h=" << c.h << " theta=" << c.theta << " alpha=" << c.alpha << " heading=" << h;
    }
  }
}

TEST(PlannerFootprint, CircleRadiiIncludingSubCell) {
  const double cell = 1000.0;
  for (double r : {0.0, 200.0, 499.0, 999.0, 1000.0, 1414.3, 2500.0, 5000.0}) {
    const FootprintTables t({r, r}, cell);
    for (int h = 0; h < kHeadingCount; ++h) {
      const auto& f = t.footprint(h);
      EXPECT_EQ(std::set<Offset>(f.begin(), f.end()), bruteFootprint(r, r, cell, h)) << r;
    }
    if (r < 500.0) {
      ASSERT_EQ(t.footprint(0).size(), 1U);
      EXPECT_EQ(t.footprint(0)[0], (Offset{0, 0}));
    }
  }
  // The paper's 5 km radius on 1 km cells: the Gauss circle count N(5) = 81.
  EXPECT_EQ(FootprintTables({5000, 5000}, 1000).footprint(3).size(), 81U);
}

TEST(PlannerFootprint, LeadingEdgesAreExactlyTheNewCells) {
  const double cell = 1000.0;
  for (const FootprintShape s : {FootprintShape{5000, 5000}, FootprintShape{3000, 1500},
                                 FootprintShape{400, 400}, FootprintShape{2200, 2200}}) {
    for (int m = 1; m <= 4; ++m) {
      const FootprintTables t(s, cell, TurnSet(m));
      checkLeadingEdges(s, cell, t);
    }
  }
}

TEST(PlannerFootprint, LargestLeadingEdgeIsOverTheAllowedTurnsOnly) {
  // A long ellipse: turning across it uncovers far more than flying along it. With ±45° the
  // largest edge (S4's normalizer) stays the one of turns −1, 0, +1.
  const FootprintShape s{5000, 2000};
  int previous = 0;
  for (int m = 1; m <= 4; ++m) {
    const FootprintTables t(s, 1000.0, TurnSet(m));
    std::size_t largest = 0;
    for (int h = 0; h < kHeadingCount; ++h) {
      for (const Turn turn : t.turns()) {
        largest = std::max(largest, t.leadingEdge(h, turn).size());
      }
    }
    EXPECT_EQ(t.maxLeadingEdge(), static_cast<int>(largest)) << "max turn " << 45 * m;
    EXPECT_GE(t.maxLeadingEdge(), previous);
    previous = t.maxLeadingEdge();
  }
  EXPECT_GT(FootprintTables(s, 1000.0, TurnSet(2)).maxLeadingEdge(),
            FootprintTables(s, 1000.0).maxLeadingEdge());
}

TEST(PlannerFootprint, RejectsHorizonReachingOptics) {
  EXPECT_THROW(footprintFromOptics(5000, 60, 30), std::invalid_argument);
  EXPECT_NO_THROW(footprintFromOptics(5000, 60, 29));
}

}  // namespace
}  // namespace deroa::planner
