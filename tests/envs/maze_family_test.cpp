// The generated maze families: solvable before and after, the family's change, deterministic.
#include "soc/envs/maze_family.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <vector>

namespace soc {
namespace {

// Breadth-first search from the start to the goal through the cells free in both layouts (four
// neighbours, as the maze's actions move); the number of steps, or -1 if there is no such path.
int shortest_path_through_both(const MazeLayout& a, const MazeLayout& b) {
  const auto free = [&](Cell c) { return a.inside(c) && !a.is_wall(c) && !b.is_wall(c); };
  std::vector<int> dist(static_cast<std::size_t>(a.rows() * a.cols()), -1);
  std::deque<Cell> queue{a.start()};
  dist[static_cast<std::size_t>(a.index(a.start()))] = 0;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    const int d = dist[static_cast<std::size_t>(a.index(c))];
    if (c.row == a.goal().row && c.col == a.goal().col) return d;
    for (const Cell n : {Cell{c.row - 1, c.col}, Cell{c.row + 1, c.col}, Cell{c.row, c.col - 1}, Cell{c.row, c.col + 1}}) {
      if (!free(n) || dist[static_cast<std::size_t>(a.index(n))] >= 0) continue;
      dist[static_cast<std::size_t>(a.index(n))] = d + 1;
      queue.push_back(n);
    }
  }
  return -1;
}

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
      // The learned path is cut (blocking, two-wall): through the cells free both before and
      // after, the shortest path is longer than before's, so every shortest path of before has
      // a cell that is a wall after. A shortcut keeps the old path open.
      const int both = shortest_path_through_both(before, after);
      if (family == "shortcut") {
        EXPECT_EQ(both, before.shortest_path()) << seed;
      } else {
        EXPECT_TRUE(both < 0 || both > before.shortest_path()) << family << " " << seed << ": " << both;
      }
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
