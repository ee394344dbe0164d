#include "soc/envs/maze_family.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "soc/core/error.hpp"
#include "soc/core/random.hpp"

namespace soc {

const std::vector<std::string>& maze_families() {
  static const std::vector<std::string> names = {"blocking", "shortcut", "two-wall"};
  return names;
}

namespace {

using Grid = std::vector<std::string>;

std::string text_of(const Grid& g) {
  std::string out;
  for (const std::string& row : g) out += row + "\n";
  return out;
}

int below(Rng& rng, int n) { return static_cast<int>(rng.below(static_cast<std::uint64_t>(n))); }

// Two distinct rows of a wall for gaps, each a cell free on both sides of the wall.
int gap_row(Rng& rng, int rows, int other) {
  while (true) {
    const int r = below(rng, rows);
    if (r != other) return r;
  }
}

}  // namespace

std::vector<MazeLayout> generate_changing_maze(std::string_view family, std::uint64_t seed, int rows, int cols) {
  const auto& names = maze_families();
  if (std::find(names.begin(), names.end(), family) == names.end()) {
    throw std::invalid_argument(fmt::format("unknown maze family \"{}\"; the families: {}", family, fmt::join(names, ", ")));
  }
  for (int side : {rows, cols}) {
    if (side != 0 && (side < 6 || side > 64)) {
      throw std::invalid_argument(fmt::format("a generated maze's side must be 0 (drawn) or in [6, 64], got {}", side));
    }
  }
  Rng rng = make_stream(seed, "maze-family", family, 0);
  if (rows == 0) rows = 6 + below(rng, 10);
  if (cols == 0) cols = 6 + below(rng, 10);
  const std::string source = fmt::format("{} maze {}", family, seed);
  for (int attempt = 0; attempt < 10'000; ++attempt) {
    Grid g(static_cast<std::size_t>(rows), std::string(static_cast<std::size_t>(cols), '.'));
    auto at = [&](int r, int c) -> char& { return g[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]; };
    const int sr = below(rng, rows), gr = below(rng, rows);
    // The walls across: columns 2 .. cols-3, so that S and G have room.
    std::vector<int> walls;
    if (family == "two-wall") {
      const int w1 = 2 + below(rng, cols - 5);          // 2 .. cols-4
      const int w2 = w1 + 1 + below(rng, cols - 3 - w1);  // w1+1 .. cols-3
      walls = {w1, w2};
    } else {
      walls = {2 + below(rng, cols - 4)};
    }
    // Random obstacles, one cell in ten, off the walls' columns and the start and goal.
    for (int r = 0; r < rows; ++r) {
      for (int c = 1; c < cols - 1; ++c) {
        if (std::find(walls.begin(), walls.end(), c) != walls.end()) continue;
        if (rng.uniform() < 0.1) at(r, c) = '#';
      }
    }
    for (int w : walls) {
      for (int r = 0; r < rows; ++r) at(r, w) = '#';
    }
    at(sr, 0) = 'S';
    at(gr, cols - 1) = 'G';
    Grid before = g, after = g;
    for (int w : walls) {
      const int a = below(rng, rows), b = gap_row(rng, rows, a);
      before[static_cast<std::size_t>(a)][static_cast<std::size_t>(w)] = '.';
      after[static_cast<std::size_t>(b)][static_cast<std::size_t>(w)] = '.';
      if (family == "shortcut") after[static_cast<std::size_t>(a)][static_cast<std::size_t>(w)] = '.';
    }
    try {
      MazeLayout l1 = MazeLayout::parse(text_of(before), source + " (before)");
      MazeLayout l2 = MazeLayout::parse(text_of(after), source + " (after)");
      const bool ok = family == "shortcut" ? l2.shortest_path() < l1.shortest_path()
                                           : l2.shortest_path() >= l1.shortest_path();
      if (ok) return {std::move(l1), std::move(l2)};
    } catch (const ConfigError&) {
      // unsolvable: draw again
    }
  }
  throw std::runtime_error(fmt::format("{}: no solvable maze of the family in 10000 draws", source));
}

}  // namespace soc
