#pragma once
// Parameter checks shared by every constructor: each throws std::invalid_argument
// with the parameter's name, the valid range and the value it got.
#include <string_view>

namespace soc {

void require_finite(std::string_view name, double value);
/// value finite and value >= low
void require_finite_at_least(std::string_view name, double value, double low);
/// value finite and value > low
void require_finite_above(std::string_view name, double value, double low);
/// value finite and low <= value <= high
void require_in_range(std::string_view name, double value, double low, double high);
/// low < value <= high
void require_in_half_open(std::string_view name, double value, double low, double high);

}  // namespace soc
