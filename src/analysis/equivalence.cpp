#include "analysis/equivalence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "results/summary.h"
#include "sim/outcome.h"

namespace hrisim {
namespace {

// The continued fraction of the regularized incomplete beta function I_x(a, b) (modified Lentz;
// converges fast for x < (a + 1) / (a + b + 2)).
double BetaFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < kEps) break;
  }
  return h;
}

double IncompleteBeta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaFraction(a, b, x) / a;
  return 1.0 - front * BetaFraction(b, a, 1.0 - x) / b;
}

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

struct Sample {
  std::size_t n = 0;
  double mean = 0, sd = 0;
};

Sample Describe(const std::vector<double>& v) {
  const MetricStats s = ComputeStats(v);
  return {s.n, s.mean, s.n >= 2 ? s.sd : 0.0};
}

// TOST of the difference cand − ref against ±margin: p = the larger of the two one-sided
// p-values, with the distribution function `cdf` of the standardized difference.
template <typename Cdf>
void Tost(double diff, double margin, double se, Cdf cdf, EquivalenceTest* t) {
  const double p_low = 1.0 - cdf((diff + margin) / se);  // H0: diff ≤ −margin
  const double p_high = cdf((diff - margin) / se);       // H0: diff ≥ +margin
  t->p = std::max(p_low, p_high);
}

// Welch's t on the means; margin = margin_sd × the pooled standard deviation.
void TestMeans(const std::vector<double>& ref, const std::vector<double>& cand, const EquivalenceConfig& config,
               EquivalenceTest* t) {
  const Sample r = Describe(ref), c = Describe(cand);
  t->n_ref = r.n, t->n_cand = c.n, t->ref = r.mean, t->cand = c.mean;
  const double diff = c.mean - r.mean;
  t->margin = config.margin_sd * std::sqrt(0.5 * (r.sd * r.sd + c.sd * c.sd));
  if (r.n < 2 || c.n < 2) {
    t->note = "fewer than 2 values on a side";
    return;
  }
  const double vr = r.sd * r.sd / r.n, vc = c.sd * c.sd / c.n;
  t->se = std::sqrt(vr + vc);
  if (t->se == 0) {  // both constant: equivalent exactly when equal
    t->pass = std::abs(diff) <= 1e-12 * std::max(1.0, std::abs(r.mean));
    t->p = t->pass ? 0.0 : 1.0;
    t->note = "no spread on either side";
    return;
  }
  const double df = (vr + vc) * (vr + vc) / (vr * vr / (r.n - 1) + vc * vc / (c.n - 1));  // Welch–Satterthwaite
  Tost(
      diff, t->margin, t->se, [df](double x) { return StudentTCdf(x, df); }, t);
  t->pass = t->p < config.alpha;
}

// The difference of two shares, normal approximation with each side's own variance.
void TestShares(const std::vector<double>& ref, const std::vector<double>& cand, const EquivalenceConfig& config,
                EquivalenceTest* t) {
  const Sample r = Describe(ref), c = Describe(cand);
  t->n_ref = r.n, t->n_cand = c.n, t->ref = r.mean, t->cand = c.mean;
  t->margin = config.share_margin;
  const double diff = c.mean - r.mean;
  t->se = std::sqrt(r.mean * (1 - r.mean) / r.n + c.mean * (1 - c.mean) / c.n);
  if (t->se == 0) {  // 0 or 1 on both sides
    t->pass = std::abs(diff) < t->margin;
    t->p = t->pass ? 0.0 : 1.0;
    t->note = "no spread on either side";
    return;
  }
  Tost(diff, t->margin, t->se, NormalCdf, t);
  t->pass = t->p < config.alpha;
}

std::string FiltersText(const BaselineCheck& c) {
  std::string s;
  for (const auto& [k, v] : c.filters) s += fmt::format(" [{}={}]", k, v);
  return s;
}

class Tester {
 public:
  Tester(const std::string& ref, const std::string& cand, const EquivalenceConfig& config)
      : ref_(ref), cand_(cand), config_(config) {}

  // The variants a selector stands for: its own, or every variant of either run for `*`.
  std::vector<std::string> Variants(const std::string& scenario, const std::string& variant) {
    if (variant != "*") return {variant};
    std::vector<std::string> out = ref_.Variants(scenario);
    for (const std::string& v : cand_.Variants(scenario))
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    return out;
  }

  void Mean(const BaselineCheck& c, MetricSelector m) {
    for (const std::string& v : Variants(c.scenario, m.variant)) {
      m.variant = v;
      const std::string text = fmt::format("mean {}{}", m.Text().substr(v.size() + 1), FiltersText(c));
      if (Seen(c.scenario, v, text)) continue;
      EquivalenceTest t = Start(c.scenario, v, text, false);
      std::string why_ref, why_cand;
      const auto ref = ref_.Values(c, m, &why_ref);
      const auto cand = cand_.Values(c, m, &why_cand);
      Decide(ref, cand, why_ref, why_cand, &t, [&](const auto& a, const auto& b) { TestMeans(a, b, config_, &t); });
      tests_.push_back(t);
    }
  }

  void Share(BaselineCheck c) {
    for (const std::string& v : Variants(c.scenario, c.metric.variant)) {
      c.metric.variant = v;
      const std::string text = fmt::format("share {} {} {}{}", c.metric.columns[0], c.op, c.value, FiltersText(c));
      if (Seen(c.scenario, v, text)) continue;
      EquivalenceTest t = Start(c.scenario, v, text, true);
      std::string why_ref, why_cand;
      const auto ref = ref_.RateValues(c, &why_ref);
      const auto cand = cand_.RateValues(c, &why_cand);
      Decide(ref, cand, why_ref, why_cand, &t, [&](const auto& a, const auto& b) { TestShares(a, b, config_, &t); });
      tests_.push_back(t);
    }
  }

  // Every variant's share of each outcome, beside what the baseline states.
  void Outcomes(const std::string& scenario) {
    for (const TrialOutcome o : kTrialOutcomes) {
      BaselineCheck c;
      c.kind = BaselineCheck::Kind::kRate;
      c.scenario = scenario;
      c.metric = {"*", {"outcome"}};
      c.op = std::string("=");
      c.value = fmt::format("{}", TrialOutcomeName(o));
      const std::size_t before = tests_.size();
      Share(c);
      // An outcome neither run had in a variant says nothing: left out.
      tests_.erase(std::remove_if(tests_.begin() + before, tests_.end(),
                                  [](const EquivalenceTest& t) { return t.ref == 0 && t.cand == 0; }),
                   tests_.end());
    }
  }

  bool Has(const std::string& scenario) { return ref_.Has(scenario) || cand_.Has(scenario); }
  std::vector<EquivalenceTest> Take() { return std::move(tests_); }

 private:
  bool Seen(const std::string& scenario, const std::string& variant, const std::string& text) {
    const std::string key = fmt::format("{}\n{}\n{}", scenario, variant, text);
    if (std::find(seen_.begin(), seen_.end(), key) != seen_.end()) return true;
    seen_.push_back(key);
    return false;
  }

  static EquivalenceTest Start(const std::string& scenario, const std::string& variant, const std::string& text,
                               bool share) {
    EquivalenceTest t;
    t.experiment = scenario;
    t.variant = variant;
    t.metric = text;
    t.share = share;
    return t;
  }

  // Both samples present: the test; neither: nothing to compare (equivalent, say why); one: a
  // failure naming the side that has no values.
  template <typename Run>
  static void Decide(const std::optional<std::vector<double>>& ref, const std::optional<std::vector<double>>& cand,
                     const std::string& why_ref, const std::string& why_cand, EquivalenceTest* t, Run run) {
    if (ref && cand) return run(*ref, *cand);
    t->n_ref = ref ? ref->size() : 0;
    t->n_cand = cand ? cand->size() : 0;
    t->ref = t->cand = std::numeric_limits<double>::quiet_NaN();
    t->pass = !ref && !cand;
    t->note = !ref && !cand ? std::string("no values in either run")
              : !ref        ? fmt::format("reference: {}", why_ref)
                            : fmt::format("candidate: {}", why_cand);
  }

  CheckSampler ref_, cand_;
  EquivalenceConfig config_;
  std::vector<EquivalenceTest> tests_;
  std::vector<std::string> seen_;
};

}  // namespace

double StudentTCdf(double t, double df) {
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = 0.5 * IncompleteBeta(0.5 * df, 0.5, df / (df + t * t));
  return t > 0 ? 1.0 - tail : tail;
}

std::vector<EquivalenceTest> TestEquivalence(const std::string& reference_dir, const std::string& candidate_dir,
                                             const std::vector<Baseline>& baselines, const EquivalenceConfig& config,
                                             const std::vector<std::string>& only) {
  Tester tester(reference_dir, candidate_dir, config);
  std::vector<std::string> scenarios;
  for (const Baseline& b : baselines)
    for (const BaselineCheck& c : b.checks) {
      if (!only.empty() && std::find(only.begin(), only.end(), c.scenario) == only.end()) continue;
      if (!tester.Has(c.scenario)) continue;  // in neither run: not part of this comparison
      if (std::find(scenarios.begin(), scenarios.end(), c.scenario) == scenarios.end()) {
        scenarios.push_back(c.scenario);
        tester.Outcomes(c.scenario);
      }
      switch (c.kind) {
        case BaselineCheck::Kind::kStatistic:
          tester.Mean(c, c.metric);
          break;
        case BaselineCheck::Kind::kOrder:
          tester.Mean(c, c.metric);
          tester.Mean(c, c.right);
          break;
        case BaselineCheck::Kind::kRate:
          tester.Share(c);
          break;
      }
    }
  return tester.Take();
}

std::string FormatEquivalenceReport(const std::string& reference_dir, const std::string& candidate_dir,
                                    const EquivalenceConfig& config, const std::vector<EquivalenceTest>& tests) {
  auto num = [](double v) { return std::isnan(v) ? std::string("–") : fmt::format("{:.4g}", v); };
  std::string out = "# Equivalence check\n\n";
  out += fmt::format("Reference `{}`, candidate `{}`.\n\n", reference_dir, candidate_dir);
  out += fmt::format(
      "Two one-sided tests (TOST) per experiment, variant and metric, each at α = {}: a mean (Welch's t) is "
      "equivalent when its difference is shown within ± {} pooled standard deviations, a share of trials (normal "
      "approximation) within ± {} (docs/equivalence.md).\n\n",
      config.alpha, config.margin_sd, config.share_margin);
  std::vector<std::string> experiments;
  for (const EquivalenceTest& t : tests)
    if (std::find(experiments.begin(), experiments.end(), t.experiment) == experiments.end())
      experiments.push_back(t.experiment);
  std::size_t failed = 0;
  out += "| experiment | tests | passed | failed |\n|---|---|---|---|\n";
  for (const std::string& e : experiments) {
    std::size_t n = 0, fail = 0;
    for (const EquivalenceTest& t : tests)
      if (t.experiment == e) ++n, fail += !t.pass;
    failed += fail;
    out += fmt::format("| {} | {} | {} | {} |\n", e, n, n - fail, fail);
  }
  out += fmt::format("\n{} tests: {} passed, {} failed\n", tests.size(), tests.size() - failed, failed);
  if (failed > 0) {
    out += "\n## Failed\n\n";
    for (const EquivalenceTest& t : tests)
      if (!t.pass)
        out += fmt::format("- {} {}: {}: reference {}, candidate {} (margin ± {}, p {}){}\n", t.experiment, t.variant,
                           t.metric, num(t.ref), num(t.cand), num(t.margin), num(t.p),
                           t.note.empty() ? std::string() : fmt::format("; {}", t.note));
  }
  out += "\n## Every test\n\n";
  out +=
      "| experiment | variant | metric | n ref | n cand | reference | candidate | difference | margin | p | result |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const EquivalenceTest& t : tests)
    out +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | ± {} | {} | {}{} |\n", t.experiment, t.variant, t.metric,
                    t.n_ref, t.n_cand, num(t.ref), num(t.cand), num(t.cand - t.ref), num(t.margin), num(t.p),
                    t.pass ? "pass" : "FAIL", t.note.empty() ? std::string() : fmt::format(" ({})", t.note));
  return out;
}

}  // namespace hrisim
