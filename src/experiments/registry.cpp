#include "soc/experiments/registry.hpp"

#include <fmt/format.h>

#include "soc/core/error.hpp"
#include "soc/experiments/compare.hpp"
#include "soc/experiments/helplessness.hpp"
#include "soc/experiments/infants.hpp"
#include "soc/experiments/maze.hpp"
#include "soc/experiments/reaching.hpp"

namespace soc {

const std::vector<ExperimentDef>& experiments() {
  static const std::vector<ExperimentDef> all = {
      {"maze", "the changing maze of the paper's Fig. 5: annealed Q agents against the frustration agent",
       "configs/maze.toml", maze_experiment, plot_maze},
      {"reaching", "the reaching robot of the paper's Figs. 6-7: global frustration, elation at walking onset",
       "configs/reaching.toml", reaching_experiment, plot_reaching},
      {"infants", "the infant reaching study of the paper's Fig. 2, simulated: 9-month-olds, non-walkers, walkers",
       "configs/infants.toml", infants_experiment, plot_infants},
      {"helplessness", "beyond the paper: learned helplessness, goal lowering and response variation",
       "configs/helplessness.toml", helplessness_experiment, plot_helplessness, false},
      {"compare", "every exploration method on every changing maze, with statistics and rankings (--sweep: "
                  "parameter sensitivity)",
       "configs/compare.toml", compare_experiment, plot_compare, false, false},
  };
  return all;
}

const ExperimentDef& find_experiment(std::string_view name) {
  std::string known;
  for (const ExperimentDef& e : experiments()) {
    if (e.name == name) return e;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw ConfigError(fmt::format("unknown experiment \"{}\"; known: {}", name, known));
}

}  // namespace soc
