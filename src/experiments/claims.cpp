#include "soc/experiments/claims.hpp"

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
  }
  return false;
}

void write_claims(const std::filesystem::path& file, const std::vector<Claim>& claims) {
  CsvWriter csv(file, {"id", "description", "value", "comparison", "threshold", "pass"});
  for (const Claim& c : claims) {
    if (!c.skipped.empty()) {
      csv.row(c.id, c.description + " (skipped: " + c.skipped + ")", "", to_string(c.comparison), "", "skipped");
    } else {
      csv.row(c.id, c.description, c.value, to_string(c.comparison), c.threshold, c.pass() ? "true" : "false");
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
    out += fmt::format("  {:<{}}  {}  {:>10.4g} {} {:<8.4g}  {}\n", c.id, width, c.verdict(), c.value,
                       to_string(c.comparison), c.threshold, c.description);
  }
  return out;
}

std::string format_failed_claims(const std::vector<Claim>& claims, std::string_view prefix) {
  std::string out;
  for (const Claim& c : claims) {
    if (c.failed()) {
      out += fmt::format("  {}{}: measured {:.4g}, needs {} {:.4g}: {}\n", prefix, c.id, c.value,
                         to_string(c.comparison), c.threshold, c.description);
    }
  }
  return out;
}

}  // namespace soc
