// The generated maze families: solvable before and after, the family's change, deterministic.
#include "soc/envs/maze_family.hpp"

#include <gtest/gtest.h>

namespace soc {
namespace {

TEST(MazeFamily, EveryFamilyGivesSolvableMazesWithItsChange) {
  for (const std::string& family : maze_families()) {
    for (std::uint64_t seed = 0; seed < 300; ++seed) {
      const std::vector<MazeLayout> m = generate_changing_maze(family, seed);
      ASSERT_EQ(m.size(), 2u);
      const MazeLayout &before = m[0], &after = m[1];
      EXPECT_GE(before.rows(), 6);
      EXPECT_LE(before.rows(), 15);
      EXPECT_GE(before.cols(), 6);
      EXPECT_LE(before.cols(), 15);
      EXPECT_EQ(before.rows(), after.rows());
      EXPECT_EQ(before.cols(), after.cols());
      EXPECT_EQ(before.start(), after.start());
      EXPECT_EQ(before.goal(), after.goal());
      EXPECT_GT(before.shortest_path(), 0) << family << " " << seed;  // MazeLayout::parse rejects unsolvable ones
      EXPECT_GT(after.shortest_path(), 0) << family << " " << seed;
      if (family == "shortcut") {
        EXPECT_LT(after.shortest_path(), before.shortest_path()) << seed;
      } else {
        EXPECT_GE(after.shortest_path(), before.shortest_path()) << family << " " << seed;
      }
      // The learned path is cut (blocking, two-wall): some cell free before is a wall after.
      bool closed = false;
      for (int r = 0; r < before.rows(); ++r) {
        for (int c = 0; c < before.cols(); ++c) closed |= !before.is_wall({r, c}) && after.is_wall({r, c});
      }
      EXPECT_EQ(closed, family != "shortcut") << family << " " << seed;
    }
  }
}

TEST(MazeFamily, TheSameSeedGivesTheSameMaze) {
  for (const std::string& family : maze_families()) {
    const auto a = generate_changing_maze(family, 7), b = generate_changing_maze(family, 7);
    EXPECT_EQ(a[0].to_text(), b[0].to_text());
    EXPECT_EQ(a[1].to_text(), b[1].to_text());
    EXPECT_NE(a[0].to_text(), generate_changing_maze(family, 8)[0].to_text());
  }
  const auto sized = generate_changing_maze("two-wall", 3, 12, 9);
  EXPECT_EQ(sized[0].rows(), 12);
  EXPECT_EQ(sized[0].cols(), 9);
  EXPECT_THROW(generate_changing_maze("spiral", 0), std::invalid_argument);
  EXPECT_THROW(generate_changing_maze("blocking", 0, 5, 9), std::invalid_argument);
}

}  // namespace
}  // namespace soc
