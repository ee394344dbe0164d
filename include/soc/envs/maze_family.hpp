#pragma once
// Generated changing mazes, in families, for robustness beyond the paper's one reconstructed maze.
//
// A family says how the maze changes at the switch (S on the left column, G on the right, walls
// across with gaps, a few random obstacles; the grid's edge is a wall):
//   blocking  one wall across; its gap moves: the learned path is cut and a detour of equal or
//             greater length opens (shortest path after >= before)
//   shortcut  one wall across with one gap; a second gap opens at the switch and the old one stays,
//             and the new path is shorter (after < before)
//   two-wall  two walls across, each with a gap; both learned gaps close and a gap elsewhere in
//             each wall opens (after >= before), as the paper's M1/M2
// A maze is drawn from its seed (a PCG64 stream of its own): the same (family, seed, rows, cols)
// gives the same two layouts on every machine. rows or cols 0 draws the side from the seed, 6 to 15.
// Every generated maze is solvable before and after (drawn again until it is), and its shortest
// paths are those of soc::MazeLayout.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "soc/envs/maze.hpp"

namespace soc {

/// The family names, for errors and the configuration's choices.
const std::vector<std::string>& maze_families();

/// The two layouts (before and after the switch) of a generated maze; std::invalid_argument for an
/// unknown family or a side outside [6, 64] (0: drawn).
std::vector<MazeLayout> generate_changing_maze(std::string_view family, std::uint64_t seed, int rows = 0, int cols = 0);

}  // namespace soc
