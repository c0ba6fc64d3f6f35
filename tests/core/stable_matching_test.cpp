#include "core/quad/stable_matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/errors.h"

namespace sketchlift::quad {
namespace {

/// True when no two participants prefer each other to their partners (lower cost preferred).
bool is_stable(const Eigen::MatrixXd& c, const std::vector<int>& partner) {
  const int n = static_cast<int>(c.rows());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (partner[a] == b) continue;
      const bool a_wants = partner[a] < 0 || c(a, b) < c(a, partner[a]);
      const bool b_wants = partner[b] < 0 || c(b, a) < c(b, partner[b]);
      if (a_wants && b_wants) return false;
    }
  return true;
}

TEST(StableMatching, IrvingSixPersonExample) {
  // Irving (1985) / the classic six-person instance, 0-based; its unique stable matching is
  // {1,6}, {2,3}, {4,5} in 1-based names.
  const std::vector<std::vector<int>> prefs = {
      {3, 5, 1, 4, 2}, {5, 2, 4, 0, 3}, {3, 4, 0, 5, 1},
      {1, 5, 4, 0, 2}, {3, 1, 2, 5, 0}, {4, 0, 3, 1, 2}};
  const StableMatching m = stable_matching(prefs);
  ASSERT_FALSE(m.odd_party.has_value());
  EXPECT_EQ(m.partner, (std::vector<int>{5, 2, 1, 4, 3, 0}));
}

TEST(StableMatching, NoStableMatchingGivesOddParty) {
  // a: b c d, b: c a d, c: a b d, d: anything. Everyone rejects d; a, b, c form an odd party.
  const std::vector<std::vector<int>> prefs = {{1, 2, 3}, {2, 0, 3}, {0, 1, 3}, {0, 1, 2}};
  const StableMatching m = stable_matching(prefs);
  ASSERT_TRUE(m.odd_party.has_value());
  std::vector<int> party = *m.odd_party;
  std::sort(party.begin(), party.end());
  EXPECT_EQ(party, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m.partner[3], -1);
}

TEST(StableMatching, SquareMatchesOppositeSides) {
  Eigen::MatrixXd c(4, 4);
  c << 0, 0.4, 0.07, 0.4,
       0.4, 0, 0.4, 0.07,
       0.07, 0.4, 0, 0.4,
       0.4, 0.07, 0.4, 0;
  const StableMatching m = stable_matching(c);
  ASSERT_FALSE(m.odd_party.has_value());
  EXPECT_EQ(m.partner, (std::vector<int>{2, 3, 0, 1}));
}

TEST(StableMatching, RandomSymmetricCostsGiveStablePerfectMatchings) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 11;
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) c(i, j) = c(j, i) = u(rng);
    const StableMatching m = stable_matching(c);
    ASSERT_FALSE(m.odd_party.has_value()) << "trial " << trial;
    const int unmatched = static_cast<int>(std::count(m.partner.begin(), m.partner.end(), -1));
    EXPECT_EQ(unmatched, n % 2) << "trial " << trial;
    for (int i = 0; i < n; ++i)
      if (m.partner[i] >= 0) {
        EXPECT_EQ(m.partner[m.partner[i]], i);
      }
    EXPECT_TRUE(is_stable(c, m.partner)) << "trial " << trial;
  }
}

TEST(StableMatching, GreedySymmetricAnswerIsFound) {
  // With symmetric strict costs the unique stable matching pairs the cheapest pair first.
  Eigen::MatrixXd c(6, 6);
  c << 0, .9, .8, .1, .7, .6,
       .9, 0, .2, .5, .95, .85,
       .8, .2, 0, .3, .4, .45,
       .1, .5, .3, 0, .35, .65,
       .7, .95, .4, .35, 0, .25,
       .6, .85, .45, .65, .25, 0;
  const StableMatching m = stable_matching(c);
  EXPECT_EQ(m.partner, (std::vector<int>{3, 2, 1, 0, 5, 4}));
}

TEST(StableMatching, EquilateralTriangleIsAnOddParty) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Constant(3, 3, 0.5);
  const StableMatching m = stable_matching(c);
  ASSERT_TRUE(m.odd_party.has_value());
  std::vector<int> party = *m.odd_party;
  std::sort(party.begin(), party.end());
  EXPECT_EQ(party, (std::vector<int>{0, 1, 2}));
}

TEST(StableMatching, OddCountLeavesExactlyOneOut) {
  Eigen::MatrixXd c(5, 5);
  c << 0, .1, .5, .6, .7,
       .1, 0, .55, .65, .75,
       .5, .55, 0, .2, .8,
       .6, .65, .2, 0, .9,
       .7, .75, .8, .9, 0;
  const StableMatching m = stable_matching(c);
  ASSERT_FALSE(m.odd_party.has_value());
  EXPECT_EQ(m.partner, (std::vector<int>{1, 0, 3, 2, -1}));
}

TEST(StableMatching, CostAveragesFollowTheThesis) {
  Eigen::MatrixXd c(4, 4);
  c << 0, .4, .1, .4, .4, 0, .4, .3, .1, .4, 0, .4, .4, .3, .4, 0;
  const std::vector<int> p{2, 3, 0, 1};
  EXPECT_NEAR(matching_cost_squared_mean(c, p), (2 * .01 + 2 * .09) / 4, 1e-12);
  EXPECT_NEAR(matching_cost_mean(c, p), 0.2, 1e-12);
  EXPECT_NEAR(matching_cost_worst(c, p), 0.3, 1e-12);
}

TEST(StableMatching, RejectsMalformedPreferences) {
  EXPECT_THROW(stable_matching(std::vector<std::vector<int>>{{1}, {1}}), InvalidInput);
  EXPECT_THROW(stable_matching(std::vector<std::vector<int>>{{1, 1}, {0, 2}, {0, 1}}), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::quad

namespace sketchlift::quad {
namespace {
TEST(StableMatching, IndexTieBreakingNeverGivesAnOddParty) {
  StableMatchingOptions o;
  o.cyclic_ties = false;
  const StableMatching m = stable_matching(Eigen::MatrixXd::Constant(3, 3, 0.5), o);
  EXPECT_FALSE(m.odd_party.has_value());
  EXPECT_EQ(m.partner, (std::vector<int>{1, 0, -1}));
}
}  // namespace
}  // namespace sketchlift::quad
