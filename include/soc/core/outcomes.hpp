#pragma once
// The outcome events of a task, as an agent with frustration reads them: an environment names
// its events (the maze's move, bump and goal) and the paper's outcome A_o of each (Table 1), and
// an agent's `outcomes` table may set others (its type's header says how).
#include <string>
#include <vector>

namespace soc {

struct OutcomeEvents {
  std::vector<std::string> names;  ///< names[i]: the key of event index i in an `outcomes` table
  std::vector<double> defaults;    ///< defaults[i]: its A_o when the table does not set it
};

}  // namespace soc
