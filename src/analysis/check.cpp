#include "analysis/check.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/core.h>

#include "common/io.h"
#include "results/csv_table.h"
#include "results/summary.h"
#include "sim/outcome.h"

namespace hrisim {
namespace {

const std::vector<std::string> kStatistics = {"median", "mean", "q1", "q3", "min", "max"};

std::string Trim(std::string s) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
  s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
  return s;
}

std::optional<double> ParseNumber(const std::string& text) {
  const std::string t = Trim(text);
  if (t.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

std::string Num(double v) { return fmt::format("{:.4g}", v); }

bool IsStatistic(const std::string& s) {
  return std::find(kStatistics.begin(), kStatistics.end(), s) != kStatistics.end();
}

// "variant.col + col": the variant is the text before the first dot unless given explicitly.
MetricSelector ParseSelector(const ConfigNode& at, const std::string& text, const std::optional<std::string>& variant) {
  MetricSelector s;
  std::vector<std::string> terms(1);
  for (const char ch : text) {
    if (ch == '+')
      terms.emplace_back();
    else
      terms.back() += ch;
  }
  for (std::string term : terms) {
    term = Trim(term);
    if (term.empty()) at.Fail(fmt::format("'{}': empty term in a metric", text));
    if (s.columns.empty() && !variant) {
      const std::size_t dot = term.find('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == term.size())
        at.Fail(
            fmt::format("'{}': expected VARIANT.COLUMN (e.g. context.robot.time_to_goal_s), or give `variant:`", term));
      s.variant = term.substr(0, dot);
      term = term.substr(dot + 1);
    }
    if (term.find_first_of(" \t") != std::string::npos)
      at.Fail(fmt::format("'{}': a column name has no spaces (sums are written a + b)", term));
    // Columns are agent names and metric names joined by '.' (README "trials.csv").
    const bool column_chars =
        std::all_of(term.begin(), term.end(), [](char c) { return c == '.' || IsValidName(std::string(1, c)); });
    if (!column_chars) at.Fail(fmt::format("'{}': a column name is made of A-Z, a-z, 0-9, '_', '-' and '.'", term));
    s.columns.push_back(term);
  }
  if (s.columns.empty()) at.Fail("expected a metric, found nothing");
  if (variant) s.variant = *variant;
  if (s.variant != "*" && !IsValidName(s.variant))
    at.Fail(fmt::format("'{}': variant '{}' is not a variant name (docs/scenario-format.md#names)", text, s.variant));
  return s;
}

// Splits "left OP right" at the first comparison operator.
void SplitComparison(const ConfigNode& at, const std::string& text, std::string* left, std::string* op,
                     std::string* right) {
  const std::size_t p = text.find_first_of("!<>=");
  if (p == std::string::npos) at.Fail(fmt::format("'{}': expected a comparison (one of = != < <= > >=)", text));
  std::string o(1, text[p]);
  if (p + 1 < text.size() && text[p + 1] == '=') o += '=';
  if (o == "!") at.Fail(fmt::format("'{}': '!' must be '!='", text));
  *left = Trim(text.substr(0, p));
  *right = Trim(text.substr(p + o.size()));
  *op = o == "==" ? "=" : o;
  if (right->find_first_of("!<>=") != std::string::npos)
    at.Fail(fmt::format("'{}': one comparison per check (found a second operator in '{}')", text, *right));
}

bool Compare(double a, const std::string& op, double b) {
  if (op == "=") return a == b;
  if (op == "!=") return a != b;
  if (op == "<") return a < b;
  if (op == "<=") return a <= b;
  if (op == ">") return a > b;
  return a >= b;
}

BaselineCheck ParseCheck(const ConfigNode& n, const std::string& scenario) {
  std::vector<std::string> kinds = kStatistics;
  kinds.insert(kinds.end(), {"rate", "order"});
  std::vector<std::string> allowed = kinds;
  allowed.insert(allowed.end(), {"within", "at_least", "at_most", "variant", "where", "by"});
  n.CheckKeys(allowed);
  BaselineCheck c;
  c.scenario = scenario;
  c.where = n.Where();
  std::string kind;
  for (const std::string& k : kinds) {
    if (!n.Has(k)) continue;
    if (!kind.empty())
      n.Fail(fmt::format("a check is one statistic, rate or order; found both '{}' and '{}'", kind, k));
    kind = k;
  }
  if (kind.empty()) n.Fail("a check needs one of: median, mean, q1, q3, min, max, rate, order");
  const ConfigNode body = n[kind];
  const std::string text = body.AsString();
  std::optional<std::string> variant;
  if (n.Has("variant")) variant = n["variant"].AsString();

  if (n.Has("where")) {
    const ConfigNode w = n["where"];
    if (!w.IsMap()) w.Fail("`where` is a map of column: value");
    for (const auto& kv : w.node) {
      const std::string key = kv.first.as<std::string>();
      c.filters.emplace_back(key, w[key].AsString());
    }
  }
  if (n.Has("within")) {
    if (n.Has("at_least") || n.Has("at_most")) n.Fail("give `within: [a, b]` or `at_least`/`at_most`, not both");
    const ConfigNode w = n["within"];
    const std::vector<double> v = w.AsDoubles();
    if (v.size() != 2 || v[0] > v[1]) w.Fail("`within` is [low, high] with low <= high");
    c.at_least = v[0];
    c.at_most = v[1];
  }
  if (n.Has("at_least")) c.at_least = n["at_least"].AsDouble();
  if (n.Has("at_most")) c.at_most = n["at_most"].AsDouble();

  if (kind == "order") {
    c.kind = BaselineCheck::Kind::kOrder;
    if (c.at_least || c.at_most) n.Fail("an `order` has no bounds (within, at_least, at_most)");
    c.statistic = n.GetString("by", "median");
    if (!IsStatistic(c.statistic))
      n["by"].Fail(fmt::format("`by` is one of median, mean, q1, q3, min, max; found '{}'", c.statistic));
    std::string left, right;
    SplitComparison(body, text, &left, &c.op, &right);
    if (c.op == "=" || c.op == "!=") body.Fail(fmt::format("'{}': an order is one of < <= > >=", text));
    c.metric = ParseSelector(body, left, variant);
    c.right = ParseSelector(body, right, variant);
    return c;
  }
  if (n.Has("by")) n["by"].Fail("`by` belongs to an `order`");
  if (!c.at_least && !c.at_most)
    n.Fail(fmt::format("a `{}` check needs `within: [a, b]`, `at_least` or `at_most`", kind));
  if (kind == "rate") {
    c.kind = BaselineCheck::Kind::kRate;
    std::string left;
    SplitComparison(body, text, &left, &c.op, &c.value);
    c.metric = ParseSelector(body, left, variant);
    if (c.metric.columns.size() != 1) body.Fail(fmt::format("'{}': a rate's condition is on one column", text));
    if (c.op != "=" && c.op != "!=" && !ParseNumber(c.value))
      body.Fail(fmt::format("'{}': {} compares numbers; '{}' is not one", text, c.op, c.value));
    if (c.metric.columns.front() == "outcome" && !ParseTrialOutcome(c.value)) {
      std::string known;
      for (TrialOutcome o : kTrialOutcomes) known += (known.empty() ? "" : ", ") + std::string(TrialOutcomeName(o));
      body.Fail(fmt::format("'{}': '{}' is not a trial outcome; known: {}", text, c.value, known));
    }
    if ((c.at_least && (*c.at_least < 0 || *c.at_least > 1)) || (c.at_most && (*c.at_most < 0 || *c.at_most > 1)))
      n.Fail("a rate's bounds are fractions in [0, 1]");
    return c;
  }
  c.kind = BaselineCheck::Kind::kStatistic;
  c.statistic = kind;
  c.metric = ParseSelector(body, text, variant);
  return c;
}

struct LoadedTable {
  std::optional<CsvTable> table;
  std::string path;
  std::string missing;  // why there is no table
};

class Evaluator {
 public:
  explicit Evaluator(std::string dir) : dir_(std::move(dir)) {}

  CheckResult Evaluate(const BaselineCheck& c) {
    CheckResult r;
    r.check = &c;
    const LoadedTable& t = Table(c.scenario);
    if (!t.table) {
      r.measured = t.missing;
      return r;
    }
    std::string why;
    switch (c.kind) {
      case BaselineCheck::Kind::kStatistic: {
        std::optional<MetricStats> s = Stats(c, c.metric, &why);
        if (!s) break;
        const double v = Pick(*s, c.statistic);
        r.measured = fmt::format("{} (n {})", Num(v), s->n);
        r.pass = Within(c, v);
        return r;
      }
      case BaselineCheck::Kind::kRate: {
        const std::optional<std::vector<double>> hit = RateValues(c, &why);
        if (!hit) break;
        std::size_t hits = 0;
        for (const double h : *hit) hits += h > 0;
        const double rate = static_cast<double>(hits) / static_cast<double>(hit->size());
        r.measured = fmt::format("{} ({}/{})", Num(rate), hits, hit->size());
        r.pass = Within(c, rate);
        return r;
      }
      case BaselineCheck::Kind::kOrder: {
        std::optional<MetricStats> a = Stats(c, c.metric, &why);
        if (!a) break;
        std::optional<MetricStats> b = Stats(c, c.right, &why);
        if (!b) break;
        const double va = Pick(*a, c.statistic), vb = Pick(*b, c.statistic);
        r.measured = fmt::format("{} {} {} (n {}, {})", Num(va), c.op, Num(vb), a->n, b->n);
        r.pass = Compare(va, c.op, vb);
        return r;
      }
    }
    r.measured = why;
    return r;
  }

 private:
  const LoadedTable& Table(const std::string& scenario) {
    auto it = tables_.find(scenario);
    if (it != tables_.end()) return it->second;
    LoadedTable t;
    t.path = (std::filesystem::path(dir_) / scenario / "trials.csv").string();
    std::error_code ec;
    if (!std::filesystem::exists(t.path, ec)) {
      t.missing = fmt::format("no results: {} not found", t.path);
    } else {
      t.table = ParseCsv(ReadFile(t.path, "trials.csv"), t.path);
      if (t.table->rows.empty()) {
        t.table.reset();
        t.missing = fmt::format("no trials in {}", t.path);
      }
    }
    return tables_.emplace(scenario, std::move(t)).first->second;
  }

  static int Column(const LoadedTable& t, const std::string& name, std::string* why) {
    const int i = ColumnIndex(*t.table, name);
    if (i < 0) *why = fmt::format("no column '{}' in {}", name, t.path);
    return i;
  }

  // Rows of `variant` (or all for "*") that pass the check's filters; false (and why) if none.
  static bool Select(const LoadedTable& t, const BaselineCheck& c, const std::string& variant,
                     std::vector<std::size_t>* rows, std::string* why) {
    const int vcol = Column(t, "variant", why);
    if (vcol < 0) return false;
    std::vector<std::pair<int, std::string>> filters;
    for (const auto& [name, value] : c.filters) {
      const int col = Column(t, name, why);
      if (col < 0) return false;
      filters.emplace_back(col, value);
    }
    std::vector<std::string> variants;
    for (std::size_t i = 0; i < t.table->rows.size(); ++i) {
      const auto& f = t.table->rows[i].fields;
      if (std::find(variants.begin(), variants.end(), f[vcol]) == variants.end()) variants.push_back(f[vcol]);
      if (variant != "*" && f[vcol] != variant) continue;
      bool keep = true;
      for (const auto& [col, value] : filters) {
        const std::optional<double> a = ParseNumber(f[col]), b = ParseNumber(value);
        keep = keep && (a && b ? *a == *b : f[col] == value);
      }
      if (keep) rows->push_back(i);
    }
    if (!rows->empty()) return true;
    if (variant != "*" && std::find(variants.begin(), variants.end(), variant) == variants.end()) {
      std::string have;
      for (const std::string& v : variants) have += (have.empty() ? "" : ", ") + v;
      *why = fmt::format("no trials of variant '{}' (have: {})", variant, have);
    } else {
      *why = "no trials match `where`";
    }
    return false;
  }

 public:
  // A kRate check's condition per selected trial: 1 where it holds, 0 where not.
  std::optional<std::vector<double>> RateValues(const BaselineCheck& c, std::string* why) {
    const LoadedTable& t = Table(c.scenario);
    if (!t.table) {
      *why = t.missing;
      return std::nullopt;
    }
    std::vector<std::size_t> rows;
    const int col = Column(t, c.metric.columns[0], why);
    if (col < 0 || !Select(t, c, c.metric.variant, &rows, why)) return std::nullopt;
    const std::optional<double> b = ParseNumber(c.value);
    std::vector<double> hit;
    for (std::size_t i : rows) {
      const std::string& cell = t.table->rows[i].fields[col];
      const std::optional<double> a = ParseNumber(cell);
      bool h = false;
      if (a && b)
        h = Compare(*a, c.op, *b);
      else if (c.op == "=")
        h = cell == c.value;
      else if (c.op == "!=")
        h = cell != c.value;
      hit.push_back(h ? 1.0 : 0.0);
    }
    return hit;
  }

  std::optional<MetricStats> Stats(const BaselineCheck& c, const MetricSelector& m, std::string* why) {
    std::optional<std::vector<double>> values = Values(c, m, why);
    if (!values) return std::nullopt;
    return ComputeStats(*values);
  }

  // The selector's value (its columns summed) in every selected trial that has all of them.
  std::optional<std::vector<double>> Values(const BaselineCheck& c, const MetricSelector& m, std::string* why) {
    const LoadedTable& t = Table(c.scenario);
    if (!t.table) {
      *why = t.missing;
      return std::nullopt;
    }
    std::vector<int> cols;
    for (const std::string& name : m.columns) {
      cols.push_back(Column(t, name, why));
      if (cols.back() < 0) return std::nullopt;
    }
    std::vector<std::size_t> rows;
    if (!Select(t, c, m.variant, &rows, why)) return std::nullopt;
    std::vector<double> values;
    for (std::size_t i : rows) {
      const auto& f = t.table->rows[i].fields;
      double sum = 0.0;
      bool complete = true;
      for (std::size_t k = 0; k < cols.size(); ++k) {
        const std::string& cell = f[cols[k]];
        if (cell.empty()) {
          complete = false;
          break;
        }
        const std::optional<double> v = ParseNumber(cell);
        if (!v) {
          *why = fmt::format("column '{}' is not numeric (trial {}: '{}')", m.columns[k], f[0], cell);
          return std::nullopt;
        }
        sum += *v;
      }
      if (complete) values.push_back(sum);
    }
    if (values.empty()) {
      *why = fmt::format("{}: no values in {} trials", m.Text(), rows.size());
      return std::nullopt;
    }
    return values;
  }

  // The variants of a scenario's trials, in the order they first appear (empty without results).
  std::vector<std::string> Variants(const std::string& scenario) {
    std::vector<std::string> out;
    const LoadedTable& t = Table(scenario);
    if (!t.table) return out;
    const int vcol = ColumnIndex(*t.table, "variant");
    if (vcol < 0) return out;
    for (const CsvRecord& r : t.table->rows)
      if (std::find(out.begin(), out.end(), r.fields[vcol]) == out.end()) out.push_back(r.fields[vcol]);
    return out;
  }

  bool Has(const std::string& scenario) { return Table(scenario).table.has_value(); }

 private:
  static double Pick(const MetricStats& s, const std::string& statistic) {
    if (statistic == "mean") return s.mean;
    if (statistic == "q1") return s.q1;
    if (statistic == "q3") return s.q3;
    if (statistic == "min") return s.min;
    if (statistic == "max") return s.max;
    return s.median;
  }

  static bool Within(const BaselineCheck& c, double v) {
    return (!c.at_least || v >= *c.at_least) && (!c.at_most || v <= *c.at_most);
  }

  std::string dir_;
  std::map<std::string, LoadedTable> tables_;
};

}  // namespace

std::string MetricSelector::Text() const {
  std::string s = variant + "." + (columns.empty() ? "" : columns[0]);
  for (std::size_t i = 1; i < columns.size(); ++i) s += " + " + columns[i];
  return s;
}

std::string BaselineCheck::Text() const {
  std::string s;
  switch (kind) {
    case Kind::kStatistic:
      s = statistic + " " + metric.Text();
      break;
    case Kind::kRate:
      s = fmt::format("rate {} {} {}", metric.Text(), op, value);
      break;
    case Kind::kOrder:
      s = fmt::format("{}{} {} {}", statistic == "median" ? "" : statistic + " ", metric.Text(), op, right.Text());
      break;
  }
  for (const auto& [k, v] : filters) s += fmt::format(" [{}={}]", k, v);
  return s;
}

std::string BaselineCheck::Expected() const {
  if (kind == Kind::kOrder) return fmt::format("{}s {}", statistic, op);
  if (at_least && at_most) return fmt::format("in [{}, {}]", Num(*at_least), Num(*at_most));
  if (at_least) return fmt::format(">= {}", Num(*at_least));
  return fmt::format("<= {}", Num(*at_most));
}

Baseline ParseBaseline(const ConfigNode& root) {
  root.CheckKeys({"scenarios"});
  Baseline b;
  b.file = *root.file;
  const ConfigNode scenarios = root["scenarios"];
  if (!scenarios.IsMap()) scenarios.Fail("`scenarios` maps a results folder (e1-crossing, ...) to a list of checks");
  for (const auto& kv : scenarios.node) {
    const std::string name = kv.first.as<std::string>();
    const ConfigNode list = scenarios[name];
    if (!list.IsSequence()) list.Fail(fmt::format("'{}': expected a list of checks", name));
    for (std::size_t i = 0; i < list.size(); ++i) b.checks.push_back(ParseCheck(list.At(i), name));
  }
  return b;
}

Baseline LoadBaseline(const std::string& path) { return ParseBaseline(LoadYamlFile(path)); }

std::vector<CheckResult> EvaluateBaseline(const Baseline& baseline, const std::string& results_dir) {
  Evaluator e(results_dir);
  std::vector<CheckResult> out;
  for (const BaselineCheck& c : baseline.checks) out.push_back(e.Evaluate(c));
  return out;
}

struct CheckSampler::Impl {
  explicit Impl(std::string dir) : evaluator(std::move(dir)) {}
  Evaluator evaluator;
};

CheckSampler::CheckSampler(std::string results_dir) : impl_(std::make_unique<Impl>(std::move(results_dir))) {}
CheckSampler::~CheckSampler() = default;

std::optional<std::vector<double>> CheckSampler::Values(const BaselineCheck& c, const MetricSelector& m,
                                                        std::string* why) {
  return impl_->evaluator.Values(c, m, why);
}

std::optional<std::vector<double>> CheckSampler::RateValues(const BaselineCheck& c, std::string* why) {
  return impl_->evaluator.RateValues(c, why);
}

std::vector<std::string> CheckSampler::Variants(const std::string& scenario) {
  return impl_->evaluator.Variants(scenario);
}

bool CheckSampler::Has(const std::string& scenario) { return impl_->evaluator.Has(scenario); }

std::string FormatCheckReport(const std::vector<CheckResult>& results) {
  std::vector<std::array<std::string, 5>> rows = {{"scenario", "check", "measured", "expected", "result"}};
  for (const CheckResult& r : results)
    rows.push_back({r.check->scenario, r.check->Text(), r.measured, r.check->Expected(), r.pass ? "pass" : "FAIL"});
  std::array<std::size_t, 5> width{};
  for (const auto& row : rows)
    for (std::size_t k = 0; k < 5; ++k) width[k] = std::max(width[k], row[k].size());
  std::string out;
  for (const auto& row : rows) {
    for (std::size_t k = 0; k < 5; ++k) out += k + 1 < 5 ? fmt::format("{:<{}}  ", row[k], width[k]) : row[k] + "\n";
  }
  std::size_t failed = 0;
  for (const CheckResult& r : results) failed += !r.pass;
  out += fmt::format("{} checks: {} passed, {} failed\n", results.size(), results.size() - failed, failed);
  for (const CheckResult& r : results) {
    if (r.pass) continue;
    out += fmt::format("FAILED {}: {}: {}, expected {} ({})\n", r.check->scenario, r.check->Text(), r.measured,
                       r.check->Expected(), r.check->where);
  }
  return out;
}

}  // namespace hrisim
