#pragma once
// A claim of the paper checked from a run's data: a measured value, a stated
// threshold, the comparison between them, and whether it holds. Written to
// claims.csv (id,description,value,comparison,threshold,pass) and printed.
#include <filesystem>
#include <string>
#include <vector>

namespace soc {

enum class Comparison { kAtMost, kAtLeast };

struct Claim {
  std::string id;
  std::string description;
  double value = 0.0;
  Comparison comparison = Comparison::kAtMost;
  double threshold = 0.0;
  [[nodiscard]] bool pass() const;
};

void write_claims(const std::filesystem::path& file, const std::vector<Claim>& claims);
/// A readable table, one claim a line, with PASS or FAIL.
std::string format_claims(const std::vector<Claim>& claims);
std::string_view to_string(Comparison c);

}  // namespace soc
