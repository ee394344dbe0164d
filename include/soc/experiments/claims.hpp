#pragma once
// A claim of the paper checked from a run's data: a measured value, a stated
// threshold, the comparison between them, and whether it holds. Written to
// claims.csv (id,description,value,comparison,threshold,pass) and printed;
// pass is true, false or skipped.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace soc {

/// How the measured value must compare with the threshold: <=, >=, < or >.
enum class Comparison { kAtMost, kAtLeast, kBelow, kAbove };

struct Claim {
  std::string id;
  std::string description;
  double value = 0.0;
  Comparison comparison = Comparison::kAtMost;
  double threshold = 0.0;
  /// Why the claim could not be checked in this configuration (e.g. an agent it
  /// names is absent); empty when it was checked. A skipped claim neither passes
  /// nor counts as a failure; it is listed as "skipped".
  std::string skipped{};
  [[nodiscard]] bool pass() const;
  [[nodiscard]] bool failed() const { return skipped.empty() && !pass(); }
  /// "PASS", "FAIL" or "SKIP".
  [[nodiscard]] std::string_view verdict() const;
};

/// A claim that cannot be checked here, with the reason.
Claim skipped_claim(std::string id, std::string description, std::string reason);

void write_claims(const std::filesystem::path& file, const std::vector<Claim>& claims);
/// A readable table, one claim a line, with PASS or FAIL.
std::string format_claims(const std::vector<Claim>& claims);
/// The failed claims only, one a line, each id after `prefix` (e.g. "maze/"), with the
/// measured value and what it needed.
std::string format_failed_claims(const std::vector<Claim>& claims, std::string_view prefix = {});
std::string_view to_string(Comparison c);

}  // namespace soc
