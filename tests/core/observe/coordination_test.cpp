// Z and Z⁴ with iterative rattler removal (SPEC §3) on hand-made contact graphs.

#include "observe/coordination.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

namespace jam::core {
namespace {

using Contacts = std::vector<std::pair<std::int32_t, std::int32_t>>;

// Grains 0–4: complete graph K5 (degree 4 each). A chain hangs on it:
//   7 — 6 (1 contact: a rattler),
//   6 — {7, 5, 0, 1} (4 contacts; 3 once 7 is gone),
//   5 — {6, 2, 3, 4} (4 contacts; 3 once 6 is gone).
// Grain 8 touches nothing. Removing 7 makes 6 a rattler, which makes 5 one.
Contacts cluster_with_rattler_chain() {
  Contacts c;
  for (std::int32_t a = 0; a < 5; ++a) {
    for (std::int32_t b = a + 1; b < 5; ++b) {
      c.emplace_back(a, b);
    }
  }
  c.insert(c.end(), {{7, 6}, {6, 5}, {6, 0}, {1, 6}, {5, 2}, {5, 3}, {4, 5}});
  return c;
}

TEST(Coordination, RattlerChainIsRemovedIterativelyLeavingTheCore) {
  const Contacts c = cluster_with_rattler_chain();
  ASSERT_EQ(c.size(), 17u);
  const Coordination z = coordination(9, c);
  EXPECT_NEAR(z.mean, 34.0 / 9.0, 1e-15);  // Z = M/N, M counts each contact twice
  EXPECT_EQ(z.non_rattlers, 5);            // only K5 survives
  EXPECT_NEAR(z.non_rattler, 4.0, 1e-15);  // Z⁴ = 20/5
  EXPECT_NEAR(z.rattler_fraction, 4.0 / 9.0, 1e-15);
  // The order in which contacts are listed, and their orientation, do not matter.
  Contacts shuffled = c;
  std::mt19937_64 rng(7);
  for (auto& [a, b] : shuffled) {
    if (rng() % 2 == 0) {
      std::swap(a, b);
    }
  }
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  const Coordination again = coordination(9, shuffled);
  EXPECT_EQ(again.non_rattlers, z.non_rattlers);
  EXPECT_EQ(again.non_rattler, z.non_rattler);
  EXPECT_EQ(again.rattler_fraction, z.rattler_fraction);
}

TEST(Coordination, CoreWithUnequalDegreesKeepsItsContacts) {
  Contacts c = cluster_with_rattler_chain();
  // Grain 9 touching 0, 1, 2, 3: four contacts, stays; the core now has M⁴ = 2·14.
  c.insert(c.end(), {{9, 0}, {9, 1}, {2, 9}, {3, 9}});
  const Coordination z = coordination(10, c);
  EXPECT_NEAR(z.mean, 42.0 / 10.0, 1e-15);
  EXPECT_EQ(z.non_rattlers, 6);
  EXPECT_NEAR(z.non_rattler, 28.0 / 6.0, 1e-15);
  EXPECT_NEAR(z.rattler_fraction, 0.4, 1e-15);
  // With a threshold of 1 contact only the isolated grain 8 is a rattler.
  const Coordination one = coordination(10, c, 1);
  EXPECT_EQ(one.non_rattlers, 9);
  EXPECT_NEAR(one.non_rattler, 42.0 / 9.0, 1e-15);
  EXPECT_NEAR(one.rattler_fraction, 0.1, 1e-15);
}

TEST(Coordination, ARingOfTwoContactGrainsCollapsesEntirely) {
  // A ring where every grain has 2 contacts: all rattlers, Z⁴ = 0 by convention.
  Contacts ring;
  for (std::int32_t i = 0; i < 12; ++i) {
    ring.emplace_back(i, (i + 1) % 12);
  }
  const Coordination z = coordination(12, ring);
  EXPECT_NEAR(z.mean, 2.0, 1e-15);
  EXPECT_EQ(z.non_rattlers, 0);
  EXPECT_EQ(z.non_rattler, 0.0);
  EXPECT_EQ(z.rattler_fraction, 1.0);
  const Coordination empty = coordination(0, {});
  EXPECT_EQ(empty.mean, 0.0);
  EXPECT_EQ(empty.non_rattlers, 0);
}

}  // namespace
}  // namespace jam::core
