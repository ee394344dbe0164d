#include "soc/core/random.hpp"

#include <set>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace soc {
namespace {

TEST(Random, SameKeySameStream) {
  Rng a(123), b(123);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(Random, StreamsDependOnEveryPartOfTheKey) {
  std::set<std::uint64_t> firsts;
  firsts.insert(make_stream(0, "maze", "frustration", 0).next());
  firsts.insert(make_stream(1, "maze", "frustration", 0).next());
  firsts.insert(make_stream(0, "reaching", "frustration", 0).next());
  firsts.insert(make_stream(0, "maze", "annealed-0.05", 0).next());
  firsts.insert(make_stream(0, "maze", "frustration", 1).next());
  EXPECT_EQ(firsts.size(), 5u);
}

TEST(Random, KeyDerivationIsStable) {
  // A change here changes every published result: it must be deliberate.
  EXPECT_EQ(stream_key(0, "maze", "frustration", 0), 0x7981186b55eccaf0ULL);
  EXPECT_EQ(hash_name(""), 0xcbf29ce484222325ULL);  // FNV-1a offset basis
  EXPECT_EQ(hash_name("a"), 0xaf63dc4c8601ec8cULL);  // FNV-1a("a"), published test vector
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);        // SplitMix64's first output from state 0
}

TEST(Random, UniformIsInTheUnitInterval) {
  Rng rng(5);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(Random, BelowIsUniformOnItsRange) {
  Rng rng(9);
  std::vector<int> count(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const auto k = rng.below(7);
    ASSERT_LT(k, 7u);
    ++count[k];
  }
  for (int c : count) EXPECT_NEAR(c, 10000, 450);  // ~5 standard deviations
  EXPECT_EQ(rng.below(1), 0u);
}

TEST(Rng, ItsStateRestoresTheStreamWhereItWas) {
  Rng a(42);
  EXPECT_EQ(a.state(), "42 0 0");
  for (int i = 0; i < 1000; ++i) (void)a.next();
  EXPECT_EQ(a.state(), "42 0 1000");
  Rng b = Rng::from_state(a.state());
  EXPECT_TRUE(a == b);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
  // A count past 2^64 draws: the high word.
  const Rng far = Rng::from_state("7 1 5");
  EXPECT_EQ(far.state(), "7 1 5");
  for (const char* bad : {"", "42", "42 0", "42 0 0 0", "42 0 x", "-1 0 0", "42  0 0", "42 0 0 "}) {
    EXPECT_THROW((void)Rng::from_state(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace soc
