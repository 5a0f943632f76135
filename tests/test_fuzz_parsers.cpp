// The bounded, seeded version of the parser fuzzer (tests/fuzz/parse_one.h; the long libFuzzer
// run is scripts/fuzz.sh): the project's own scenarios, baselines and a trials.csv, mutated
// byte-wise and structurally with a fixed seed, each mutant through its parser in a child
// process held to a memory cap. It parses or throws ConfigError; a crash, another exception, a
// hang or exhausting the cap fails the test with the input that did it.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/config_error.h"
#include "fixture.h"
#include "fuzz/parse_one.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;
using fuzz::Target;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Seed {
  Target target;
  std::string text;
};

std::vector<Seed> Seeds() {
  std::vector<Seed> out;
  for (const auto& e : fs::recursive_directory_iterator(test::SourceDir() + "/scenarios")) {
    if (e.path().extension() != ".yaml" || e.path().filename() == "experiments.yaml") continue;
    std::string text = Slurp(e.path());
    // Worlds by absolute path: the mutant lives in a scratch folder.
    for (std::size_t p = text.find("world: "); p != std::string::npos; p = text.find("world: ", p + 1)) {
      const std::size_t end = text.find('\n', p);
      const std::string rel = text.substr(p + 7, end - p - 7);
      const std::string name = fs::path(rel.substr(0, rel.find(' '))).filename().string();
      text.replace(p, end - p, "world: $W/" + name);
    }
    out.push_back({Target::kSweepFile, text});
  }
  out.push_back({Target::kSweepFile, Slurp(test::SourceDir() + "/tests/data/sweep-crossing.yaml")});
  for (const char* set :
       {"agents.robot.limits.max_speed_mps=0.3", "timing={timeout_s: 2, deadlock_window_s: 1}", "agents.0.goal=[1, 2]",
        "seed=42", "trials=3", "variants={a: {seed: 1}, b: {}}", "sweep={timing.timeout_s: [1, 2]}"})
    out.push_back({Target::kOverride, set});
  for (const auto& e : fs::directory_iterator(test::SourceDir() + "/baselines"))
    if (e.path().extension() == ".yaml") out.push_back({Target::kBaseline, Slurp(e.path())});
  for (const char* reply :
       {R"({"type":"command","v_mps":0.2,"omega_radps":-0.1})",
        R"({"type":"path","path":[[0,2.4],[1.0,2.0],[3.5,2.4]]})", R"({"type":"error","message":"why"})"})
    out.push_back({Target::kPlannerReply, reply});
  out.push_back({Target::kPluginReply, std::string("\x01\0\0\0\0\0\0\0", 8) + std::string(32, '\x3f')});
  out.push_back({Target::kRecording, Slurp(test::SourceDir() + "/models/recordings/eth/obsmat.txt").substr(0, 4000)});
  out.push_back({Target::kTrialsCsv,
                 "trial_id,scenario,variant,seed,outcome,sim_time_s,robot.outcome,message\n"
                 "default/0/0,t,default,1,success,3.5,reached,\n"
                 "default/0/1,t,default,2,error,0,,\"a \"\"quoted\"\", message\n"
                 "with a newline\"\n"});
  return out;
}

// Byte flips, insertions of YAML/CSV syntax, deletions, duplicated and swapped lines.
std::string Mutate(const std::string& in, std::mt19937_64& rng) {
  static const std::vector<std::string> kTokens = {"&a ",
                                                   "*a",
                                                   "[",
                                                   "]",
                                                   "{",
                                                   "}",
                                                   ":",
                                                   ": ",
                                                   ",",
                                                   "\"",
                                                   "'",
                                                   "\n",
                                                   "  ",
                                                   "- ",
                                                   "#",
                                                   "!!",
                                                   "? ",
                                                   "|",
                                                   ">",
                                                   ".nan",
                                                   "-1",
                                                   "1e308",
                                                   "99999999999999999999",
                                                   "~",
                                                   "null",
                                                   "\t",
                                                   "\r",
                                                   std::string(1, '\0'),
                                                   "<<: *a",
                                                   "%YAML 1.2\n",
                                                   "---\n"};
  std::string s = in;
  const int edits = 1 + static_cast<int>(rng() % 8);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = s.empty() ? 0 : rng() % (s.size() + 1);
    switch (rng() % 6) {
      case 0:
        if (!s.empty() && at < s.size()) s[at] = static_cast<char>(rng());
        break;
      case 1:
        s.insert(at, kTokens[rng() % kTokens.size()]);
        break;
      case 2:
        s.erase(at, std::min<std::size_t>(s.size() - std::min(at, s.size()), rng() % 16));
        break;
      case 3: {  // a line duplicated: repeated keys
        const std::size_t b = s.rfind('\n', at == 0 ? 0 : at - 1);
        const std::size_t begin = b == std::string::npos ? 0 : b + 1;
        const std::size_t end = s.find('\n', begin);
        const std::string line = s.substr(begin, end == std::string::npos ? std::string::npos : end - begin + 1);
        s.insert(begin, line);
        break;
      }
      case 4: {  // a chunk copied elsewhere (nesting, aliases to far anchors)
        const std::size_t from = s.empty() ? 0 : rng() % s.size();
        s.insert(at, s.substr(from, rng() % 64));
        break;
      }
      default:
        if (!s.empty()) s.insert(at, std::string(1 + rng() % 80, "[{ -"[rng() % 4]));
    }
    if (s.size() > (1u << 16)) s.resize(1u << 16);
  }
  return s;
}

TEST(FuzzParsers, SeededMutationsParseOrThrowConfigError) {
  const std::vector<Seed> seeds = Seeds();
  ASSERT_GT(seeds.size(), 10u);
  const std::string dir = test::TempDir();
  const std::string worlds = test::SourceDir() + "/models/worlds";
  const std::string failure = dir + "/failing-input.txt";
  // HRISIM_FUZZ_SECONDS lengthens the run (default: a bounded few seconds for ctest).
  const char* env = std::getenv("HRISIM_FUZZ_SECONDS");
  const double budget_s = env ? std::atof(env) : 20.0;

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The memory cap: an alias bomb or a count allocated up front ends here as bad_alloc.
    const rlimit cap{2ull << 30, 2ull << 30};
    if (!std::getenv("HRISIM_SANITIZED")) setrlimit(RLIMIT_AS, &cap);  // ASan reserves terabytes of address space
    alarm(static_cast<unsigned>(budget_s) + 120);                      // a hang inside one input ends as SIGALRM
    std::mt19937_64 rng(20261215);
    const auto t0 = std::chrono::steady_clock::now();
    long runs = 0;
    while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < budget_s) {
      const Seed& seed = seeds[rng() % seeds.size()];
      const std::string input = Mutate(seed.text, rng);
      std::ofstream(failure, std::ios::binary | std::ios::trunc) << fuzz::TargetName(seed.target) << "\n" << input;
      try {
        fuzz::ParseOne(seed.target, input, dir, worlds);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "not a ConfigError: %s\n", e.what());
        _exit(3);
      }
      ++runs;
    }
    std::fprintf(stderr, "fuzz: %ld inputs in %.0f s\n", runs, budget_s);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                              : "exit " + std::to_string(WEXITSTATUS(status)))
      << "; the input was:\n"
      << Slurp(failure);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hrisim
