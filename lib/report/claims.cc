#include "report/claims.h"

#include <optional>
#include <sstream>

#include "record/csv_writer.h"

namespace xstiff {
namespace {

std::optional<double> Lookup(const MetricsByVariant& metrics, const std::string& variant, const std::string& metric) {
  auto v = metrics.find(variant);
  if (v == metrics.end()) return std::nullopt;
  auto m = v->second.find(metric);
  if (m == v->second.end()) return std::nullopt;
  return m->second;
}

std::string NotApplicableWhy(const NotApplicableByVariant& not_applicable, const std::string& variant,
                             const std::string& metric) {
  auto v = not_applicable.find(variant);
  if (v == not_applicable.end()) return "";
  auto m = v->second.find(metric);
  return m == v->second.end() ? "" : m->second;
}

std::string Short(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

}  // namespace

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kReproduced: return "reproduced";
    case Verdict::kPartly: return "partly reproduced";
    case Verdict::kNotReproduced: return "not reproduced";
    case Verdict::kUnknown: return "not judged";
  }
  return "?";
}

ClaimResult EvaluateClaim(const Claim& claim, const MetricsByVariant& metrics,
                          const NotApplicableByVariant& not_applicable) {
  ClaimResult r;
  r.claim = &claim;
  r.known = true;
  r.holds = true;
  for (const ClaimCheck& c : claim.checks) {
    const auto value = Lookup(metrics, c.variant, c.metric);
    std::string line = c.variant + "." + c.metric + " = " + (value ? Short(*value) : "missing");
    if (const std::string why = NotApplicableWhy(not_applicable, c.variant, c.metric); !why.empty()) {
      r.applicable = r.known = r.holds = false;
      r.evidence.push_back(line + " — not applicable, " + why);
      continue;
    }
    if (!value) {
      r.known = r.holds = false;
      r.evidence.push_back(line);
      continue;
    }
    bool ok = true;
    if (c.min) {
      ok = ok && *value >= *c.min;
      line += ", needs ≥ " + Short(*c.min);
    }
    if (c.max) {
      ok = ok && *value <= *c.max;
      line += ", needs ≤ " + Short(*c.max);
    }
    for (const auto& [other, below] : {std::pair{c.below, true}, std::pair{c.above, false}}) {
      if (other.empty()) continue;
      const auto reference = Lookup(metrics, other, c.metric);
      if (!reference) {
        r.known = ok = false;
        line += ", " + other + " missing";
        continue;
      }
      const double bound = c.factor * *reference;
      ok = ok && (below ? *value < bound : *value > bound);
      line += std::string(", needs ") + (below ? "< " : "> ") + (c.factor != 1 ? Short(c.factor) + " × " : "") + other +
              " (" + Short(*reference) + ")";
    }
    line += ok ? " — holds" : " — fails";
    r.holds = r.holds && ok;
    r.evidence.push_back(line);
  }
  return r;
}

Verdict OverallVerdict(const std::vector<ClaimResult>& results) {
  int holding = 0, somewhere = 0, judged = 0;
  for (const ClaimResult& r : results) {
    if (!r.applicable) continue;  // neither for nor against
    if (!r.known && !r.holds_somewhere) return Verdict::kUnknown;
    ++judged;
    holding += r.holds ? 1 : 0;
    somewhere += r.holds || r.holds_somewhere ? 1 : 0;
  }
  if (judged == 0) return Verdict::kUnknown;
  if (holding == judged) return Verdict::kReproduced;
  return somewhere == 0 ? Verdict::kNotReproduced : Verdict::kPartly;
}

}  // namespace xstiff
