#pragma once
// A claim of the paper checked from a run's data: a measured value, a stated
// threshold, the comparison between them, and whether it holds. Written to
// claims.csv (id,description,value,comparison,threshold,pass,kind,threshold_high,paper,why)
// and printed; pass is true, false or skipped.
//
// A claim is a finding, not a program's success: a test claim that fails is a result of the
// paper that this model does not reproduce. Its kind says what a pass means:
//   test             the measured value could have come out either way;
//   by-construction  the model or the protocol makes it hold (`why` says how); it is reported,
//                    but it is no evidence for the paper.
// `paper` quotes the paper's words the claim checks. Thresholds are stated from those words
// (docs/results.md gives the reading of each), never moved after seeing a value.
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace soc {

/// How the measured value must compare with the threshold: <=, >=, < or >; kWithin: in the
/// closed interval [threshold, threshold_high].
enum class Comparison { kAtMost, kAtLeast, kBelow, kAbove, kWithin };

enum class ClaimKind { kTest, kByConstruction };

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
  ClaimKind kind = ClaimKind::kTest;
  std::string why{};    ///< kByConstruction: what makes it hold
  std::string paper{};  ///< the paper's words it checks
  double threshold_high = std::numeric_limits<double>::quiet_NaN();  ///< kWithin: the upper end
  [[nodiscard]] bool pass() const;
  [[nodiscard]] bool failed() const { return skipped.empty() && !pass(); }
  /// "PASS", "FAIL" or "SKIP".
  [[nodiscard]] std::string_view verdict() const;
};

/// What a set of claims says: test claims reproduced and not, claims that hold by construction,
/// and those skipped.
struct ClaimCounts {
  std::size_t reproduced = 0, not_reproduced = 0, by_construction = 0, by_construction_failed = 0, skipped = 0;
  std::vector<std::string> not_reproduced_ids;
};
ClaimCounts count_claims(const std::vector<Claim>& claims);
/// "9 of 12 tested claims reproduced; not reproduced: M4, M5, R1; 3 hold by construction; 1 skipped".
std::string claims_headline(const ClaimCounts& counts);
/// The threshold as text: "18", or "[1.5, 2.5]" for kWithin.
std::string threshold_text(const Claim& c);

/// Sets `paper` (the paper's words) on every claim whose id is `base` or starts with `base[`, and,
/// when `why` is given, makes them kByConstruction with that reason.
void annotate_claims(std::vector<Claim>& claims, std::string_view base, std::string_view paper,
                     std::string_view why = {});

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
