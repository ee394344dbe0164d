#include "soc/experiments/claims.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "soc/io/csv.hpp"

namespace soc {

std::string_view to_string(Comparison c) {
  switch (c) {
    case Comparison::kAtMost: return "<=";
    case Comparison::kAtLeast: return ">=";
    case Comparison::kBelow: return "<";
    case Comparison::kAbove: return ">";
    case Comparison::kWithin: return "in";
  }
  return "?";
}

std::string_view Claim::verdict() const {
  if (!skipped.empty()) return "SKIP";
  return pass() ? "PASS" : "FAIL";
}

Claim skipped_claim(std::string id, std::string description, std::string reason) {
  Claim c;
  c.id = std::move(id);
  c.description = std::move(description);
  c.value = std::nan("");
  c.threshold = std::nan("");
  c.skipped = std::move(reason);
  return c;
}

bool Claim::pass() const {
  if (!skipped.empty() || std::isnan(value)) return false;
  switch (comparison) {
    case Comparison::kAtMost: return value <= threshold;
    case Comparison::kAtLeast: return value >= threshold;
    case Comparison::kBelow: return value < threshold;
    case Comparison::kAbove: return value > threshold;
    case Comparison::kWithin: return value >= threshold && value <= threshold_high;
  }
  return false;
}

void annotate_claims(std::vector<Claim>& claims, std::string_view base, std::string_view paper, std::string_view why) {
  for (Claim& c : claims) {
    const bool match = c.id == base || (c.id.size() > base.size() && c.id.compare(0, base.size(), base) == 0 &&
                                        c.id[base.size()] == '[');
    if (!match) continue;
    c.paper = paper;
    if (!why.empty()) {
      c.kind = ClaimKind::kByConstruction;
      c.why = why;
    }
  }
}

std::string threshold_text(const Claim& c) {
  if (c.comparison == Comparison::kWithin) return fmt::format("[{:.4g}, {:.4g}]", c.threshold, c.threshold_high);
  return fmt::format("{:.4g}", c.threshold);
}

ClaimCounts count_claims(const std::vector<Claim>& claims) {
  ClaimCounts n;
  for (const Claim& c : claims) {
    if (!c.skipped.empty()) {
      ++n.skipped;
    } else if (c.kind == ClaimKind::kByConstruction) {
      ++(c.pass() ? n.by_construction : n.by_construction_failed);
    } else if (c.pass()) {
      ++n.reproduced;
    } else {
      ++n.not_reproduced;
      n.not_reproduced_ids.push_back(c.id);
    }
  }
  return n;
}

std::string claims_headline(const ClaimCounts& n) {
  std::string out = fmt::format("{} of {} tested claims reproduced", n.reproduced, n.reproduced + n.not_reproduced);
  if (n.not_reproduced > 0) out += fmt::format("; not reproduced: {}", fmt::join(n.not_reproduced_ids, ", "));
  out += fmt::format("; {} hold by construction", n.by_construction);
  if (n.by_construction_failed > 0) out += fmt::format(" ({} by construction FAIL: a bug)", n.by_construction_failed);
  if (n.skipped > 0) out += fmt::format("; {} skipped", n.skipped);
  return out;
}

void write_claims(const std::filesystem::path& file, const std::vector<Claim>& claims) {
  CsvWriter csv(file, {"id", "description", "value", "comparison", "threshold", "pass", "kind", "threshold_high",
                       "paper", "why"});
  for (const Claim& c : claims) {
    const char* kind = c.kind == ClaimKind::kTest ? "test" : "by-construction";
    if (!c.skipped.empty()) {
      csv.row(c.id, c.description + " (skipped: " + c.skipped + ")", "", to_string(c.comparison), "", "skipped", kind,
              "", c.paper, c.why);
    } else {
      csv.row(c.id, c.description, c.value, to_string(c.comparison), c.threshold, c.pass() ? "true" : "false", kind,
              c.threshold_high, c.paper, c.why);
    }
  }
  csv.close();
}

std::string format_claims(const std::vector<Claim>& claims) {
  std::size_t width = 2;
  for (const Claim& c : claims) width = std::max(width, c.id.size());
  std::string out;
  for (const Claim& c : claims) {
    if (!c.skipped.empty()) {
      out += fmt::format("  {:<{}}  SKIP  {} (skipped: {})\n", c.id, width, c.description, c.skipped);
      continue;
    }
    // A failed test claim is a result of the paper not reproduced here; a by-construction one is marked.
    const std::string verdict = c.kind == ClaimKind::kByConstruction ? std::string(c.pass() ? "HOLDS*" : "FAIL*")
                                : c.pass()                          ? std::string("PASS")
                                                                    : std::string("FAIL");
    out += fmt::format("  {:<{}}  {:<6}  {:>10.4g} {:>2} {:<12}  {}\n", c.id, width, verdict, c.value,
                       to_string(c.comparison), threshold_text(c), c.description);
  }
  if (std::any_of(claims.begin(), claims.end(), [](const Claim& c) { return c.kind == ClaimKind::kByConstruction; })) {
    out += "  (* holds by construction: see claims.csv, column why)\n";
  }
  return out;
}

std::string format_failed_claims(const std::vector<Claim>& claims, std::string_view prefix) {
  std::string out;
  for (const Claim& c : claims) {
    if (c.failed()) {
      out += fmt::format("  {}{}: measured {:.4g}, needs {} {}: {}\n", prefix, c.id, c.value,
                         to_string(c.comparison), threshold_text(c), c.description);
    }
  }
  return out;
}

}  // namespace soc
