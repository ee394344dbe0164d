// Fuzzes the maze file reader, MazeLayout::parse. An accepted maze must also survive the round
// trip through its own text form: to_text() parsed again is the same maze.
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "soc/envs/maze.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  soc::fuzz::only_config_errors([&] {
    const soc::MazeLayout maze = soc::MazeLayout::parse(soc::fuzz::as_text(data, size), "fuzz.txt");
    if (maze.rows() < 1 || maze.cols() < 1)
      soc::fuzz::violated("an accepted maze has at least one cell");
    if (maze.shortest_path() < 1)
      soc::fuzz::violated("an accepted maze's goal is a move or more away");
    const std::string text = maze.to_text();
    soc::MazeLayout again = maze;
    try {
      again = soc::MazeLayout::parse(text, "fuzz.txt (to_text)");
    } catch (const soc::ConfigError&) {
      soc::fuzz::violated("to_text() of an accepted maze parses again");
    }
    if (again.to_text() != text || again.start() != maze.start() || again.goal() != maze.goal() ||
        again.shortest_path() != maze.shortest_path()) {
      soc::fuzz::violated("to_text() parsed again gives the same maze");
    }
  });
  return 0;
}
