// The noise-tolerance search (analysis/tolerance_search.hpp): printable rounding of probes, the
// grid then bisection to a known threshold, all-pass and none-pass ends, non-monotone grids,
// recording in any order, and the refusals of bad grids and records.
#include "analysis/tolerance_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

namespace hb {
namespace {

TEST(RoundToPrintable, ParsesBackFromTenSignificantDigits) {
  EXPECT_EQ(roundToPrintable(0.1 + 0.2), 0.3);  // 0.30000000000000004 prints as 0.3
  EXPECT_EQ(roundToPrintable(1.0 / 3.0), 0.3333333333);
  EXPECT_EQ(roundToPrintable(0.0654375), 0.0654375);
  EXPECT_EQ(roundToPrintable(0.0), 0.0);
  EXPECT_EQ(roundToPrintable(1.0 / 3.0, 3), 0.333);
}

// Drives a search to the end with a pass predicate, returning the probes in order.
std::vector<double> drive(ToleranceSearch& s, const std::function<bool(double)>& pass) {
  std::vector<double> probes;
  while (const auto eps = s.nextProbe()) {
    probes.push_back(*eps);
    s.record(*eps, pass(*eps));
  }
  return probes;
}

std::vector<double> hundredthsGrid() {
  std::vector<double> g;
  for (int k = 0; k <= 10; ++k) g.push_back(k * 0.01);
  return g;
}

TEST(ToleranceSearch, BisectsToJustBelowAKnownThreshold) {
  ToleranceSearch s(hundredthsGrid(), 1e-4, 50);
  const std::vector<double> probes = drive(s, [](double e) { return e < 0.0373; });
  // Grid: 0..0.03 pass, 0.04 fails. Bisecting [0.03, 0.04] by hand: 0.035 P, 0.0375 F,
  // 0.03625 P, 0.036875 P, 0.0371875 P, 0.03734375 F, 0.037265625 P; the bracket is then
  // 0.01 / 2^7 = 7.8125e-5 <= 1e-4. Every midpoint has < 10 digits, so rounding keeps it.
  const std::vector<double> bisection(probes.begin() + 11, probes.end());
  EXPECT_EQ(bisection, (std::vector<double>{0.035, 0.0375, 0.03625, 0.036875, 0.0371875, 0.03734375,
                                            0.037265625}));
  const ToleranceEstimate r = s.result();
  EXPECT_EQ(r.status, ToleranceStatus::kBisected);
  EXPECT_EQ(toString(r.status), "bisected");
  EXPECT_EQ(r.epsStar, 0.037265625);
  EXPECT_EQ(r.epsPass, 0.037265625);
  EXPECT_EQ(*r.epsFail, 0.03734375);
  EXPECT_LT(r.epsStar, 0.0373);
  EXPECT_GT(r.epsStar, 0.0373 - 1e-4);
  EXPECT_EQ(r.gridPass, 0.03);
  EXPECT_EQ(*r.gridFail, 0.04);
  EXPECT_EQ(r.bisectionSteps, 7);
}

TEST(ToleranceSearch, AllPassGivesTheLargestGridEpsAsALowerBound) {
  ToleranceSearch s({0.0, 0.5, 1.0}, 1e-3, 50);
  EXPECT_EQ(drive(s, [](double) { return true; }), (std::vector<double>{0.0, 0.5, 1.0}));
  const ToleranceEstimate r = s.result();
  EXPECT_EQ(toString(r.status), "all_pass");
  EXPECT_EQ(r.epsStar, 1.0);
  EXPECT_EQ(r.gridPass, 1.0);
  EXPECT_FALSE(r.epsFail.has_value());
  EXPECT_FALSE(r.gridFail.has_value());
  EXPECT_EQ(r.bisectionSteps, 0);
}

TEST(ToleranceSearch, NonePassGivesZeroAndTheBracketToTheFirstGridEps) {
  ToleranceSearch s({0.01, 0.02}, 1e-4, 50);
  EXPECT_EQ(drive(s, [](double) { return false; }).size(), 2u);  // no bisection below 0.01
  const ToleranceEstimate r = s.result();
  EXPECT_EQ(toString(r.status), "none_pass");
  EXPECT_EQ(r.epsStar, 0.0);
  EXPECT_EQ(r.epsPass, 0.0);
  EXPECT_EQ(*r.epsFail, 0.01);
  EXPECT_EQ(*r.gridFail, 0.01);
}

TEST(ToleranceSearch, NonMonotoneGridUsesTheFirstFailure) {
  // Pass, pass, FAIL, pass, fail: 0.3 passing again must not lift eps* above 0.2.
  ToleranceSearch s({0.0, 0.1, 0.2, 0.3, 0.4}, 0.03, 50);
  for (double e : {0.0, 0.1, 0.3}) s.record(e, true);
  for (double e : {0.2, 0.4}) s.record(e, false);
  // Bracket [0.1, 0.2]: 0.15 P -> [0.15, 0.2]; 0.175 F -> [0.15, 0.175], width 0.025 <= 0.03.
  EXPECT_EQ(*s.nextProbe(), 0.15);
  s.record(0.15, true);
  EXPECT_EQ(*s.nextProbe(), 0.175);
  s.record(0.175, false);
  ASSERT_TRUE(s.done());
  const ToleranceEstimate r = s.result();
  EXPECT_EQ(r.gridPass, 0.1);
  EXPECT_EQ(*r.gridFail, 0.2);
  EXPECT_EQ(r.epsStar, 0.15);
  EXPECT_EQ(*r.epsFail, 0.175);
}

TEST(ToleranceSearch, ARecoveryAboveTheFirstFailureIsReportedNotUsed) {
  ToleranceSearch s({0.1, 0.2, 0.3, 0.4, 0.5}, 1.0, 0);
  for (double e : {0.1, 0.4, 0.5}) s.record(e, true);
  for (double e : {0.2, 0.3}) s.record(e, false);
  const ToleranceEstimate r = s.result();
  EXPECT_EQ(r.epsStar, 0.1);
  ASSERT_TRUE(r.gridRecovery.has_value());
  EXPECT_EQ(*r.gridRecovery, 0.4);  // the first pass above the failure, not the last
  ToleranceSearch m({0.1, 0.2, 0.3}, 1.0, 0);
  m.record(0.1, true), m.record(0.2, false), m.record(0.3, false);
  EXPECT_FALSE(m.result().gridRecovery.has_value());
}

TEST(ToleranceSearch, StepsNeededDeliverTheDeclaredResolutionOnEveryBracket) {
  const std::vector<double> grid = {0.005, 0.02, 0.05, 0.2};
  // Widest gap 0.15: 0.15 / 2^6 = 0.00234 > 0.002, 0.15 / 2^7 = 0.00117 <= 0.002.
  EXPECT_EQ(bisectionStepsNeeded(grid, 0.002), 7);
  EXPECT_EQ(bisectionStepsNeeded(grid, 0.2), 0);
  EXPECT_EQ(bisectionStepsNeeded({0.1}, 1e-9), 0);
  // With that many steps, every bracket the grid can leave ends at most `resolution` wide.
  for (double threshold : {0.007, 0.03, 0.0501, 0.19}) {
    ToleranceSearch s(grid, 0.002, bisectionStepsNeeded(grid, 0.002));
    drive(s, [&](double e) { return e < threshold; });
    const ToleranceEstimate r = s.result();
    ASSERT_TRUE(r.epsFail.has_value());
    EXPECT_LE(*r.epsFail - r.epsPass, 0.002 * (1 + 1e-9)) << threshold;
    EXPECT_LT(r.epsStar, threshold);
    EXPECT_GE(*r.epsFail, threshold);
  }
}

TEST(ToleranceSearch, GridMayBeRecordedInAnyOrderAndProbesWaitForIt) {
  ToleranceSearch s({0.0, 0.1, 0.2}, 0.01, 50);
  EXPECT_EQ(s.pendingGrid(), (std::vector<double>{0.0, 0.1, 0.2}));
  s.record(0.2, false);
  EXPECT_EQ(*s.nextProbe(), 0.0);
  s.record(0.0, true);
  EXPECT_EQ(s.pendingGrid(), (std::vector<double>{0.1}));
  EXPECT_EQ(*s.nextProbe(), 0.1);  // no bisection while the grid is incomplete
  EXPECT_THROW(s.result(), std::logic_error);
  s.record(0.1, true);
  EXPECT_TRUE(s.pendingGrid().empty());
  EXPECT_EQ(*s.nextProbe(), 0.15);
}

TEST(ToleranceSearch, GridAndRecordedEpsAreMatchedAsPrinted) {
  // 3 * 0.1 = 0.30000000000000004 prints as 0.3 with %.10g: the grid holds 0.3, and a value
  // read back from a result file as 0.3 is the same probe.
  ToleranceSearch s({0.0, 0.1, 3 * 0.1}, 1e-3, 50);
  EXPECT_EQ(s.grid()[2], 0.3);
  s.record(0.3, false);
  s.record(0.1, true);
  s.record(0.0, true);
  EXPECT_EQ(*s.nextProbe(), 0.2);
}

TEST(ToleranceSearch, MidpointsAreRoundedUnlessDigitsIsZero) {
  ToleranceSearch rounded({0.0, 1.0 / 3.0}, 1e-3, 50);
  rounded.record(0.0, true);
  rounded.record(1.0 / 3.0, false);
  // 0.3333333333 / 2 = 0.16666666665, whose double lies just below the tie: 0.1666666666.
  EXPECT_EQ(*rounded.nextProbe(), 0.1666666666);

  ToleranceSearch exact({0.0, 1.0 / 3.0}, 1e-3, 50, 0);
  exact.record(0.0, true);
  exact.record(1.0 / 3.0, false);
  EXPECT_EQ(*exact.nextProbe(), 0.5 * (1.0 / 3.0));
}

TEST(ToleranceSearch, StopsAfterMaxStepsWithAWideBracket) {
  ToleranceSearch s({0.0, 1.0}, 1e-6, 2);
  const std::vector<double> probes = drive(s, [](double e) { return e < 0.3; });
  EXPECT_EQ(probes, (std::vector<double>{0.0, 1.0, 0.5, 0.25}));
  const ToleranceEstimate r = s.result();
  EXPECT_EQ(r.epsStar, 0.25);
  EXPECT_EQ(*r.epsFail, 0.5);
  EXPECT_EQ(r.bisectionSteps, 2);
}

TEST(ToleranceSearch, NoBisectionWhenTheGridStepIsWithinResolution) {
  ToleranceSearch s({0.0, 1e-5}, 1e-4, 50);
  EXPECT_EQ(drive(s, [](double e) { return e == 0.0; }).size(), 2u);
  EXPECT_EQ(s.result().status, ToleranceStatus::kBisected);
  EXPECT_EQ(s.result().epsStar, 0.0);
  EXPECT_EQ(s.result().bisectionSteps, 0);
}

TEST(ToleranceSearch, StopsWhenTheBracketCannotBeSplitInTenDigits) {
  // [1, 1.000000001]: the midpoint prints as one of the ends, so no probe can narrow it.
  ToleranceSearch s({1.0, 1.000000001}, 1e-15, 50);
  s.record(1.0, true);
  s.record(1.000000001, false);
  EXPECT_TRUE(s.done());
  EXPECT_EQ(s.result().epsStar, 1.0);
}

TEST(ToleranceSearch, RejectsUnexpectedRecords) {
  ToleranceSearch s({0.0, 0.1}, 1e-3, 50);
  EXPECT_THROW(s.record(0.05, true), std::invalid_argument);  // not on the incomplete grid
  s.record(0.0, true);
  EXPECT_THROW(s.record(0.0, true), std::invalid_argument);  // twice
  s.record(0.1, false);
  EXPECT_THROW(s.record(0.07, true), std::invalid_argument);  // not the pending probe 0.05
  EXPECT_THROW(s.record(0.1, true), std::invalid_argument);   // grid done: only the probe
  EXPECT_NO_THROW(s.record(0.05, true));
}

TEST(ToleranceSearch, RejectsBadGridsAndSettings) {
  EXPECT_THROW(ToleranceSearch({}, 1e-3, 5), std::invalid_argument);
  EXPECT_THROW(ToleranceSearch({0.0, 0.2, 0.1}, 1e-3, 5), std::invalid_argument);
  EXPECT_THROW(ToleranceSearch({0.1, 0.1}, 1e-3, 5), std::invalid_argument);
  EXPECT_THROW(ToleranceSearch({-0.1, 0.1}, 1e-3, 5), std::invalid_argument);
  EXPECT_THROW(ToleranceSearch({0.0, INFINITY}, 1e-3, 5), std::invalid_argument);
  EXPECT_THROW(ToleranceSearch({0.0, 0.1}, 0.0, 5), std::invalid_argument);
  EXPECT_THROW(ToleranceSearch({0.0, 0.1}, 1e-3, -1), std::invalid_argument);
  EXPECT_THROW(ToleranceSearch({0.0, 0.1}, 1e-3, 5, 18), std::invalid_argument);
  // Distinct doubles that print alike at 10 digits would name the same trials.
  EXPECT_THROW(ToleranceSearch({0.1, 0.1 + 1e-15}, 1e-3, 5), std::invalid_argument);
}

}  // namespace
}  // namespace hb
