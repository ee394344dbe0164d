#pragma once
// `soc replicate`: every registered experiment with its paper configuration, each
// in a subfolder of the output, and report.md: each figure, each claim with its
// measured value, threshold and PASS/FAIL, the configuration and the timings.
#include "soc/experiments/common.hpp"

namespace soc {

/// Returns the exit code: 0 when every claim passed, 1 otherwise.
int replicate(const RunOptions& options);

}  // namespace soc
