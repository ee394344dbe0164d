#include "soc/core/validate.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace soc {

namespace {
[[noreturn]] void fail(std::string_view name, std::string_view range, double value) {
  throw std::invalid_argument(fmt::format("{} must be {}, got {}", name, range, value));
}
}  // namespace

void require_finite(std::string_view name, double value) {
  if (!std::isfinite(value)) fail(name, "finite", value);
}

void require_finite_at_least(std::string_view name, double value, double low) {
  if (!std::isfinite(value) || value < low) fail(name, fmt::format("finite and >= {}", low), value);
}

void require_finite_above(std::string_view name, double value, double low) {
  if (!std::isfinite(value) || !(value > low)) fail(name, fmt::format("finite and > {}", low), value);
}

void require_in_range(std::string_view name, double value, double low, double high) {
  if (!(value >= low && value <= high)) fail(name, fmt::format("in [{}, {}]", low, high), value);
}

void require_in_half_open(std::string_view name, double value, double low, double high) {
  if (!(value > low && value <= high)) fail(name, fmt::format("in ({}, {}]", low, high), value);
}

}  // namespace soc
