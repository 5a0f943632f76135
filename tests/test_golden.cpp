// Golden hashes of small trials.csv files: every experiment of scenarios/experiments.yaml, one
// crowd scenario and the encounter scenarios, run with one trial per configuration on two workers
// through the code `hrisim reproduce` and `hrisim run` use, and the FNV-1a 64 of each trials.csv
// compared with tests/data/golden_trials.yaml. The baselines' bands let a result move within
// them; this catches any change of any column of any trial (CONTRIBUTING.md "Golden hashes").
//
// Everything in trials.csv is determined by the scenario, its parameters and the seed (row order
// is the sweep's, whatever the number of workers; no wall time, version, host or path is
// written), so the whole file is hashed and no column is excluded. Floating-point results belong
// to the build platform (Debian 12, GCC 12, x86-64): on another compiler or CPU the hashes may
// differ without anything being wrong there.
//
// HRISIM_UPDATE_GOLDEN=1 rewrites the file with this build's hashes instead of comparing
// (scripts/update-golden.sh).
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "analysis/reproduce.h"
#include "batch/runner.h"
#include "batch/sweep.h"
#include "fixture.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

constexpr int kTrialsPerConfiguration = 1;
constexpr int kJobs = 2;

std::string GoldenFile() { return test::SourceDir() + "/tests/data/golden_trials.yaml"; }
std::string ScenariosDir() { return test::SourceDir() + "/scenarios"; }

// FNV-1a 64 over bytes, written here rather than taken from the library under test.
std::string Fnv1a64Hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct GoldenRun {
  std::string id;   // the scenario file's stem, and the key in the golden file
  bool experiment;  // through RunReproduction (hrisim reproduce) or LoadSweep + RunSweep (hrisim run)
};

// gtest prints a failing parameter by its id, not as bytes.
void PrintTo(const GoldenRun& run, std::ostream* os) { *os << run.id; }

// The experiments in experiments.yaml's order, then the crowd scenario, then every
// scenarios/encounters-*.yaml in name order: a new experiment or encounter file needs a hash.
std::vector<GoldenRun> GoldenRuns() {
  std::vector<GoldenRun> runs;
  for (const ExperimentPlan& p : LoadExperiments(ExperimentsFile(ScenariosDir()))) runs.push_back({p.id, true});
  runs.push_back({"crowd-crossing", false});
  std::vector<std::string> encounters;
  for (const auto& e : fs::directory_iterator(ScenariosDir())) {
    const std::string name = e.path().filename().string();
    if (name.rfind("encounters-", 0) == 0 && e.path().extension() == ".yaml") encounters.push_back(e.path().stem());
  }
  std::sort(encounters.begin(), encounters.end());
  for (const std::string& id : encounters) runs.push_back({id, false});
  return runs;
}

// The golden file: `id: hash` lines under a comment; read by hand so it stays a plain list.
std::map<std::string, std::string> ReadGolden() {
  std::map<std::string, std::string> hashes;
  std::istringstream lines(Read(GoldenFile()));
  bool in_hashes = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("trials_csv_fnv1a64:", 0) == 0) {
      in_hashes = true;
      continue;
    }
    if (!in_hashes || line.rfind("  ", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(2, colon - 2);
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(" \""));
    value.erase(value.find_last_not_of(" \"") + 1);
    hashes[key] = value;
  }
  return hashes;
}

void WriteGolden(const std::map<std::string, std::string>& hashes) {
  std::string text =
      "# FNV-1a 64 of trials.csv of each run of tests/test_golden.cpp: every experiment of\n"
      "# scenarios/experiments.yaml (`hrisim reproduce --ci --trials 1 -j2`), crowd-crossing and the\n"
      "# encounter scenarios (`hrisim run FILE --trials 1 -j2`). Written by scripts/update-golden.sh;\n"
      "# rewrite it only for a change that is meant to change results, and say so in the commit.\n";
  text += fmt::format("trials_per_configuration: {}\njobs: {}\ntrials_csv_fnv1a64:\n", kTrialsPerConfiguration, kJobs);
  for (const GoldenRun& run : GoldenRuns()) {
    const auto it = hashes.find(run.id);
    if (it != hashes.end()) text += fmt::format("  {}: \"{}\"\n", run.id, it->second);
  }
  std::ofstream(GoldenFile(), std::ios::binary) << text;
}

// Runs `run` into a fresh directory under `out` and returns the path of its trials.csv.
std::string RunTrialsCsv(const GoldenRun& run, const std::string& out) {
  if (run.experiment) {
    ReproduceOptions o;
    o.mode = ReproductionMode::kCi;
    o.out_dir = out;
    o.scenarios_dir = ScenariosDir();
    o.jobs = kJobs;
    o.only = {run.id};
    o.trials = kTrialsPerConfiguration;
    o.progress = false;
    const ReproductionReport report = RunReproduction(o);
    EXPECT_EQ(report.experiments.size(), 1u);
    for (const ExperimentRun& e : report.experiments) EXPECT_EQ(e.status, "ran") << run.id << ": " << e.note;
    return out + "/" + run.id + "/trials.csv";
  }
  SweepOverrides overrides;
  overrides.trials = kTrialsPerConfiguration;
  const Sweep sweep = LoadSweep(ScenariosDir() + "/" + run.id + ".yaml", overrides);
  RunnerOptions ro;
  ro.out_dir = out + "/" + run.id;
  ro.jobs = kJobs;
  ro.progress = false;
  const RunnerReport r = RunSweep(sweep, ro);
  EXPECT_TRUE(r.complete) << run.id;
  EXPECT_EQ(r.errors, 0u) << run.id << ": trials ended in error (see the message column)";
  return ro.out_dir + "/trials.csv";
}

class TrialsCsv : public ::testing::TestWithParam<GoldenRun> {};

TEST_P(TrialsCsv, HashIsTheCommittedOne) {
  const GoldenRun& run = GetParam();
  const std::string out = test::TempDir();
  const std::string path = RunTrialsCsv(run, out);
  const std::string csv = Read(path);
  ASSERT_FALSE(csv.empty()) << run.id << ": no trials.csv at " << path;
  const std::string actual = Fnv1a64Hex(csv);
  std::map<std::string, std::string> golden = ReadGolden();
  if (const char* update = std::getenv("HRISIM_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    golden[run.id] = actual;
    WriteGolden(golden);
    fs::remove_all(out);
    return;
  }
  const auto it = golden.find(run.id);
  ASSERT_NE(it, golden.end()) << run.id << ": no golden hash in " << GoldenFile() << " (this run's: " << actual << ", "
                              << path << "); add it with scripts/update-golden.sh";
  EXPECT_EQ(actual, it->second)
      << run.id << " drifted: its trials.csv (" << kTrialsPerConfiguration << " trial(s) per configuration, " << kJobs
      << " workers; kept at " << path << ") hashes to " << actual << ", " << GoldenFile() << " expects " << it->second
      << ". If the change is meant to change results, run scripts/update-golden.sh and commit the file, saying "
         "why (CONTRIBUTING.md \"Golden hashes\"); otherwise a change altered a trial's result.";
  if (actual == it->second) fs::remove_all(out);
}

std::string RunName(const ::testing::TestParamInfo<GoldenRun>& info) {
  std::string name = info.param.id;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Golden, TrialsCsv, ::testing::ValuesIn(GoldenRuns()), RunName);

// No hash in the file for a run that no longer exists (a renamed experiment leaves none behind).
TEST(GoldenFile, NamesOnlyRunsThatExist) {
  std::vector<std::string> ids;
  for (const GoldenRun& run : GoldenRuns()) ids.push_back(run.id);
  for (const auto& [id, hash] : ReadGolden()) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end())
        << GoldenFile() << " names " << id << ", which is not a golden run; remove it";
    EXPECT_EQ(hash.size(), 16u) << id << ": " << hash;
  }
}

}  // namespace
}  // namespace hrisim
