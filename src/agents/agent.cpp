#include "soc/agents/agent.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace soc {

double StateReader::next(std::string_view what) {
  if (at_ >= state_.size()) {
    throw std::invalid_argument(fmt::format("{}: the checkpoint ends before {} (it has {} values)", who_, what,
                                            state_.size()));
  }
  return state_[at_++];
}

double StateReader::real(std::string_view what) {
  const double v = next(what);
  if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("{}: the checkpoint's {} is not finite", who_, what));
  return v;
}

std::int64_t StateReader::integer(std::string_view what, std::int64_t low, std::int64_t high) {
  const double v = next(what);
  if (!(v >= static_cast<double>(low) && v <= static_cast<double>(high)) || v != std::floor(v)) {
    throw std::invalid_argument(
        fmt::format("{}: the checkpoint's {} = {} is not an integer in [{}, {}]", who_, what, v, low, high));
  }
  return static_cast<std::int64_t>(v);
}

void StateReader::reals(std::string_view what, std::span<double> out) {
  for (double& v : out) v = real(what);
}

void StateReader::finish() const {
  if (at_ != state_.size()) {
    throw std::invalid_argument(
        fmt::format("{}: the checkpoint has {} values, {} more than this agent's", who_, state_.size(), state_.size() - at_));
  }
}

}  // namespace soc
