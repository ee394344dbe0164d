#include "soc/envs/infant_protocol.hpp"

#include <algorithm>
#include <stdexcept>

#include <gtest/gtest.h>

namespace soc {
namespace {

TEST(InfantProtocol, EverySequenceHasTheStudysShape) {
  const ProtocolParams p;
  Rng rng(11);
  for (int session = 0; session < 500; ++session) {
    const auto s = protocol_session(p, rng);
    ASSERT_EQ(s.size(), 3u);
    for (const auto& seq : s) {
      ASSERT_EQ(seq.size(), 9u);
      for (std::size_t i : {0u, 1u, 7u, 8u}) {
        ASSERT_TRUE(seq[i] == 30.0 || seq[i] == 37.0) << "trial " << i + 1 << " is not close";
      }
      std::vector<double> middle(seq.begin() + 2, seq.begin() + 7);
      std::sort(middle.begin(), middle.end());
      ASSERT_EQ(middle, (std::vector<double>{30, 37, 47, 60, 70})) << "each distance once in the middle";
    }
  }
}

TEST(InfantProtocol, OrdersArePseudoRandomAndSeeded) {
  const ProtocolParams p;
  Rng a(3), b(3), c(4);
  EXPECT_EQ(protocol_session(p, a), protocol_session(p, b));
  // Over many sequences the 60 cm object appears at every middle position.
  std::vector<int> at(5, 0);
  for (int i = 0; i < 2000; ++i) {
    const auto seq = protocol_sequence(p, c);
    ++at[static_cast<std::size_t>(std::find(seq.begin() + 2, seq.begin() + 7, 60.0) - (seq.begin() + 2))];
  }
  for (int n : at) EXPECT_NEAR(n, 400, 80);
}

TEST(InfantProtocol, Validation) {
  ProtocolParams p;
  p.sequences = 0;
  Rng rng(1);
  EXPECT_THROW(protocol_session(p, rng), std::invalid_argument);
  p = ProtocolParams{};
  p.close = {};
  EXPECT_THROW(protocol_session(p, rng), std::invalid_argument);
  p = ProtocolParams{};
  p.close = {30};  // one close distance: both opening trials use it
  const auto seq = protocol_sequence(p, rng);
  EXPECT_EQ(seq[0], 30.0);
  EXPECT_EQ(seq[1], 30.0);
}

}  // namespace
}  // namespace soc
