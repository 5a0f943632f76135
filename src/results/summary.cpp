#include "results/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include <fmt/core.h>

#include "results/trials_csv.h"

namespace hrisim {
namespace {

bool ParseNumber(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

double Quantile(const std::vector<double>& sorted, double p) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

std::string Number(double v) { return FormatMetricValue({"", v, "", false}); }

}  // namespace

MetricStats ComputeStats(const std::vector<double>& values) {
  MetricStats s;
  s.n = values.size();
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n >= 2) {
    double ss = 0.0;
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  }
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  s.q1 = Quantile(sorted, 0.25);
  s.median = Quantile(sorted, 0.5);
  s.q3 = Quantile(sorted, 0.75);
  return s;
}

std::string FormatSummaryCsv(const CsvTable& trials, std::size_t parameter_count) {
  const TrialsCsvLayout layout{parameter_count};
  const std::size_t variant_col = TrialsCsvLayout::kVariant, outcome_col = layout.outcome();
  const std::size_t first_metric = layout.first_metric();
  const std::size_t columns = trials.header.size();
  std::string out = "variant";
  for (std::size_t p = 0; p < parameter_count && layout.parameter(p) < columns; ++p)
    out += fmt::format(",{}", FormatCsvField(trials.header[layout.parameter(p)]));
  out += ",trials";
  for (TrialOutcome o : kTrialOutcomes) out += fmt::format(",{}", TrialOutcomeName(o));
  out += ",metric,n,mean,sd,min,q1,median,q3,max\n";
  if (columns < first_metric + 1) return out;

  std::vector<std::size_t> metrics;
  for (std::size_t c = first_metric; c + 1 < columns; ++c) {
    bool numeric = true;
    double v = 0.0;
    for (const CsvRecord& r : trials.rows) numeric = numeric && (r.fields[c].empty() || ParseNumber(r.fields[c], &v));
    if (numeric) metrics.push_back(c);
  }

  // Configurations in order of first appearance (trials.csv is in the deterministic order).
  std::vector<std::vector<const CsvRecord*>> groups;
  std::map<std::vector<std::string>, std::size_t> group_of;
  for (const CsvRecord& r : trials.rows) {
    std::vector<std::string> key(r.fields.begin() + variant_col, r.fields.begin() + layout.seed());
    auto [it, added] = group_of.emplace(key, groups.size());
    if (added) groups.emplace_back();
    groups[it->second].push_back(&r);
  }
  for (const auto& rows : groups) {
    const CsvRecord& first = *rows.front();
    std::string prefix = FormatCsvField(first.fields[variant_col]);
    for (std::size_t p = 0; p < parameter_count; ++p)
      prefix += fmt::format(",{}", FormatCsvField(first.fields[layout.parameter(p)]));
    prefix += fmt::format(",{}", rows.size());
    for (TrialOutcome o : kTrialOutcomes) {
      std::size_t count = 0;
      for (const CsvRecord* r : rows) count += r->fields[outcome_col] == TrialOutcomeName(o);
      prefix += fmt::format(",{}", count);
    }
    for (std::size_t c : metrics) {
      std::vector<double> values;
      for (const CsvRecord* r : rows) {
        double v = 0.0;
        if (ParseNumber(r->fields[c], &v)) values.push_back(v);
      }
      const MetricStats s = ComputeStats(values);
      out +=
          fmt::format("{},{},{},{},{},{},{},{},{},{}\n", prefix, FormatCsvField(trials.header[c]), s.n, Number(s.mean),
                      Number(s.sd), Number(s.min), Number(s.q1), Number(s.median), Number(s.q3), Number(s.max));
    }
  }
  return out;
}

}  // namespace hrisim
