// Hostile input and faults through the real hrisim binary (issue #11): one table, each case a
// command with the files it needs, asserting the exit status (README "Exit status"), the
// message (file:line:col where it applies) and what is on disk afterwards: for exit 2 nothing
// in the case's folder changed; for faults the finished trials are intact and readable by
// Python's csv module.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fixture.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Replace(std::string* s, const std::string& token, const std::string& value) {
  for (std::size_t p = s->find(token); p != std::string::npos; p = s->find(token, p + value.size()))
    s->replace(p, token.size(), value);
}

// $D → the case's folder, $W → models/worlds, $M → models, $S → the source tree.
std::string Expand(std::string s, const std::string& dir) {
  Replace(&s, "$D", dir);
  Replace(&s, "$W", test::SourceDir() + "/models/worlds");
  Replace(&s, "$M", test::SourceDir() + "/models");
  Replace(&s, "$S", test::SourceDir());
  return s;
}

// A one-second trial in E1's room. Lines 5-9 are the robot, so messages have known lines.
std::string Scenario(const std::string& robot_name = "robot", const std::string& extra = "",
                     const std::string& world = "$W/crossing_room.xml", const std::string& start = "robot_start",
                     const std::string& goal = "robot_goal") {
  return "name: t\n"
         "world: " +
         world +
         "\n"
         "timing: {timeout_s: 1}\n"
         "agents:\n"
         "  - name: " +
         robot_name +
         "\n"
         "    kind: robot\n"
         "    start: " +
         start +
         "\n"
         "    goal: " +
         goal +
         "\n"
         "    controller: {type: go_to_goal}\n"
         "  - name: human\n"
         "    kind: human\n"
         "    start: human_start\n"
         "    behaviour: {type: script, steps: [{move_to: human_goal, speed_mps: 0.2}]}\n" +
         extra;
}

// "&a0 [x, x] / &a1 [*a0, *a0] ..." : 2^n nodes once expanded.
std::string AliasChain(int n, bool flow_map = false) {
  std::string s = flow_map ? "{k0: &a0 [x, x]" : "a0: &a0 [x, x]\n";
  // fmt, not `"literal" + std::string&&`: GCC 12's -Wrestrict misfires on that here (GCC PR
  // 105329), which fails the build with HRISIM_WERROR.
  for (int i = 1; i < n; ++i)
    s += flow_map ? fmt::format(", k{0}: &a{0} [*a{1}, *a{1}]", i, i - 1)
                  : fmt::format("a{0}: &a{0} [*a{1}, *a{1}]\n", i, i - 1);
  return flow_map ? s + "}" : s;
}

std::string Nested(int depth) { return std::string(depth, '[') + "1" + std::string(depth, ']'); }

// The crossing room with extra geometry before </worldbody>.
std::string RoomWith(const std::string& geometry) {
  std::string xml = Slurp(test::WorldFile("crossing_room"));
  Replace(&xml, "</worldbody>", geometry + "</worldbody>");
  return xml;
}
const std::string kBoxAroundGoal =
    "<geom type=\"box\" pos=\"3.5 1.9 0.5\" size=\"0.6 0.05 0.5\"/><geom type=\"box\" pos=\"3.5 2.9 0.5\" size=\"0.6 "
    "0.05 0.5\"/>"
    "<geom type=\"box\" pos=\"2.9 2.4 0.5\" size=\"0.05 0.6 0.5\"/><geom type=\"box\" pos=\"4.1 2.4 0.5\" size=\"0.05 "
    "0.6 0.5\"/>";

struct CliRun {
  int status = -1;
  std::string output;
};

CliRun Hrisim(const std::string& args, const std::string& dir) {
  const std::string log = dir + "/.output.txt";
  // `timeout`: a case that hangs (a FIFO, an exponential expansion) fails instead of blocking ctest.
  // Under the sanitizers (scripts/sanitize.sh) hrisim runs several times slower: validating 3000
  // configurations alone took longer than 120 s there.
  const std::string limit_s = std::getenv("HRISIM_SANITIZED") ? "900" : "120";
  const std::string cmd =
      "cd " + dir + " && timeout " + limit_s + " " + std::string(HRISIM_BINARY) + " " + args + " >" + log + " 2>&1";
  const int st = std::system(cmd.c_str());
  CliRun r{WIFEXITED(st) ? WEXITSTATUS(st) : -1, Slurp(log)};
  fs::remove(log);
  return r;
}

// Every regular file under dir (small ones by content, large ones by size): "nothing written".
std::map<std::string, std::string> Snapshot(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_symlink() || e.is_fifo() || e.is_character_file())
      out[rel] = "special";
    else if (e.is_directory())
      out[rel] = "dir";
    else if (e.file_size() > (1u << 20))
      out[rel] = "size " + std::to_string(e.file_size());
    else
      out[rel] = Slurp(e.path().string());
  }
  return out;
}

// Rows of a CSV file as Python's csv module reads it (-1 when it cannot).
int PythonCsvRows(const std::string& path) {
  const std::string cmd =
      "python3 -c \"import csv,sys; rows=list(csv.reader(open(sys.argv[1], newline=''))); "
      "assert all(len(r)==len(rows[0]) for r in rows); print(len(rows)-1)\" " +
      path;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[64] = "";
  const bool got = fgets(buf, sizeof(buf), p) != nullptr;
  const int rc = pclose(p);
  return got && rc == 0 ? std::atoi(buf) : -1;
}

std::string Column(const std::string& csv_path, const std::string& column, int row = 0) {
  const std::string cmd = "python3 -c \"import csv,sys; print(list(csv.DictReader(open(sys.argv[1], newline='')))[" +
                          std::to_string(row) + "][sys.argv[2]])\" " + csv_path + " " + column;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (p && fgets(buf, sizeof(buf), p)) out += buf;
  if (p) pclose(p);
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

using Files = std::vector<std::pair<std::string, std::string>>;
using Step = std::function<void(const std::string& dir)>;

struct Case {
  std::string name;
  Files files;       // relative path → text (expanded)
  std::string args;  // expanded; run in the case's folder
  int status = 2;
  std::string message;  // regex searched in stdout + stderr
  Step setup = {};      // before the run (after the files)
  Step check = {};      // after it: what must be on disk (exit 2: also "nothing changed")
};

// gtest prints a failing parameter by its name, not as bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

void MakeFifo(const std::string& path) { ASSERT_EQ(mkfifo(path.c_str(), 0644), 0); }
void RunFirst(const std::string& dir, const std::string& args) {
  const CliRun r = Hrisim(Expand(args, dir), dir);
  ASSERT_EQ(r.status, 0) << r.output;
}
void ExpectRows(const std::string& path, int rows) { EXPECT_EQ(PythonCsvRows(path), rows) << path; }

const std::string kRun = "run s.yaml -q -j1 --out $D/out";
const std::string kReproduce = "reproduce --ci --no-plots -q -j2 --only e5-lab-crossing --out $D/r --trials ";

// The one-second scenario with the robot driven by `controller` (a flow map).
std::string WithController(const std::string& controller, const std::string& extra = "") {
  std::string s = Scenario("robot", extra);
  Replace(&s, "controller: {type: go_to_goal}", "controller: " + controller);
  return s;
}
// The test plugin that misbehaves on purpose (tests/planners/hostile_plugin.c): at its
// `at_step`-th step in the process, mode 1 exit(0), 2 _exit(5), 3 the path [[1e300, -1e300]].
std::string HostilePlugin(int mode, int at_step) {
  return "{type: plugin, library: " + std::string(HRISIM_HOSTILE_PLUGIN) + ", config: {mode: " + std::to_string(mode) +
         ", at_step: " + std::to_string(at_step) + "}}";
}
// A planner over the process protocol (docs/external-planners.md) that does what `before` says
// first (Python, with `sys.argv[1]` the case's folder), then answers every step with `answer`.
std::string PythonPlanner(const std::string& before,
                          const std::string& answer = R"(b'{"type":"command","v_mps":0.1,"omega_radps":0}')") {
  return "import json, os, sys, time, signal\n" + before +
         "\nfor line in sys.stdin:\n"
         "    t = json.loads(line)['type']\n"
         "    if t == 'hello': print(json.dumps({'type': 'hello', 'protocol': 'hrisim-planner', 'version': 1}), "
         "flush=True)\n"
         "    elif t == 'reset': print('{\"type\":\"ready\"}', flush=True)\n"
         "    elif t == 'step': sys.stdout.buffer.write(" +
         answer + " + b'\\n'); sys.stdout.buffer.flush()\n";
}
const std::string kExternal = "{type: external, command: [python3, p.py, $D], step_timeout_s: 20}";
// Forks a child that writes its pid to pids and sleeps for five minutes.
const std::string kForkSleeper =
    "if os.fork() == 0:\n"
    "    open(os.path.join(sys.argv[1], 'pids'), 'a').write('%d\\n' % os.getpid())\n"
    "    os.close(0); os.close(1); os.close(2)\n"
    "    time.sleep(300); os._exit(0)\n";

// Alive: the process exists and is not a zombie (an orphan's zombie waits for its reaper).
bool Alive(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t paren = text.rfind(')');
  return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] != 'Z';
}
// Every pid written to DIR/pids has ended (within 3 s: the kernel delivers SIGKILL at once, the
// reaper may take a moment).
void ExpectNoLeftovers(const std::string& dir, std::size_t expected_pids) {
  std::vector<int> pids;
  std::ifstream in(dir + "/pids");
  for (int pid; in >> pid;) pids.push_back(pid);
  EXPECT_EQ(pids.size(), expected_pids) << "the planner's children did not start";
  for (int pid : pids) {
    for (int k = 0; k < 300 && Alive(pid); ++k) usleep(10000);
    EXPECT_FALSE(Alive(pid)) << "process " << pid << " outlived hrisim";
    if (Alive(pid)) kill(pid, SIGKILL);
  }
}
// The elapsed time since setup wrote DIR/.t0 is below `limit_s`.
void StampTime(const std::string& dir) {
  std::ofstream(dir + "/.t0") << std::chrono::steady_clock::now().time_since_epoch().count();
}
void ExpectQuick(const std::string& dir, double limit_s) {
  long long t0 = 0;
  std::ifstream(dir + "/.t0") >> t0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch() -
                                                 std::chrono::steady_clock::duration(t0))
                       .count();
  EXPECT_LT(s, limit_s) << "took " << s << " s";
}
// trials.csv is strict UTF-8 and Python's csv reads every row to the same width.
std::string StrictUtf8Message(const std::string& csv) {
  const std::string cmd =
      "python3 -c \"import csv,sys; rows=list(csv.DictReader(open(sys.argv[1], encoding='utf-8', errors='strict', "
      "newline=''))); print(ascii(rows[0]['message']))\" " +
      csv;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (p && fgets(buf, sizeof(buf), p)) out += buf;
  if (p) pclose(p);
  return out;
}

std::vector<Case> Cases() {
  const std::string ok = Scenario();
  std::vector<Case> c;
  auto add = [&](Case k) { c.push_back(std::move(k)); };

  // --- one reader: non-regular files, size cap ---
  add({"scenario_dev_zero",
       {},
       "run /dev/zero -q --out $D/out",
       2,
       "/dev/zero: cannot read scenario file: not a regular file"});
  add({"scenario_fifo",
       {},
       "run fifo.yaml -q --out $D/out",
       2,
       "fifo.yaml: cannot read scenario file: not a regular file",
       [](const std::string& d) { MakeFifo(d + "/fifo.yaml"); }});
  add({"scenario_directory", {}, "run . -q --out $D/out", 2, "cannot read scenario file: it is a directory"});
  add({"scenario_missing",
       {},
       "run nope.yaml -q --out $D/out",
       2,
       "nope.yaml: cannot read scenario file: No such file"});
  add({"scenario_too_large",
       {},
       "run big.yaml -q --out $D/out",
       2,
       "big.yaml: cannot read scenario file: .* more than the limit",
       [](const std::string& d) {
         std::ofstream(d + "/big.yaml").close(), fs::resize_file(d + "/big.yaml", 100u << 20);
       }});
  add({"world_dev_zero",
       {{"s.yaml", Scenario("robot", "", "/dev/zero")}},
       kRun,
       2,
       "/dev/zero: cannot read world file: not a regular file"});
  add({"world_fifo",
       {{"s.yaml", Scenario("robot", "", "w.xml")}},
       kRun,
       2,
       "w.xml: cannot read world file: not a regular file",
       [](const std::string& d) { MakeFifo(d + "/w.xml"); }});
  add({"world_path_too_long",
       {{"s.yaml", Scenario("robot", "", std::string(5000, 'w') + ".xml")}},
       kRun,
       2,
       "s.yaml:2:8: world file '.*' File name too long"});
  add({"scenario_path_too_long",
       {},
       "run " + std::string(5000, 's') + ".yaml -q --out $D/out",
       2,
       "cannot read scenario file: File name too long"});
  add({"world_directory",
       {{"s.yaml", Scenario("robot", "", "$W")}},
       kRun,
       2,
       "cannot read world file: it is a directory"});
  add({"validate_dev_zero", {}, "validate /dev/zero", 2, "not a regular file"});
  add({"render_fifo", {}, "render fifo.yaml --out $D/x.png", 2, "not a regular file", [](const std::string& d) {
         MakeFifo(d + "/fifo.yaml");
       }});
  add({"baseline_dev_zero",
       {},
       "check $D --baseline /dev/zero",
       2,
       "/dev/zero: cannot read YAML file: not a regular file"});
  add({"baseline_fifo",
       {},
       "check $D --baseline b.yaml",
       2,
       "b.yaml: cannot read YAML file: not a regular file",
       [](const std::string& d) { MakeFifo(d + "/b.yaml"); }});
  add({"check_trials_fifo",
       {{"b.yaml", "scenarios:\n  t:\n    - {median: default.sim_time_s, within: [0, 5]}\n"}},
       "check $D --baseline b.yaml",
       2,
       "t/trials.csv: cannot read trials.csv: not a regular file",
       [](const std::string& d) { fs::create_directories(d + "/t"), MakeFifo(d + "/t/trials.csv"); }});
  add({"resume_trials_directory",
       {{"s.yaml", ok}},
       kRun + " --resume",
       2,
       "trials.csv: cannot read trials.csv: it is a directory",
       [](const std::string& d) {
         RunFirst(d, kRun), fs::remove(d + "/out/trials.csv"), fs::create_directories(d + "/out/trials.csv");
       }});
  add({"merge_manifest_fifo", {}, "merge a --out $D/m", 2, "not a regular file", [](const std::string& d) {
         fs::create_directories(d + "/a"), MakeFifo(d + "/a/manifest.yaml");
       }});

  // --- YAML: repeated keys, alias expansion, depth ---
  add({"duplicate_top_key", {{"s.yaml", ok + "seed: 1\nseed: 2\n"}}, kRun, 2, "s.yaml:15:1: key 'seed' is repeated"});
  add({"duplicate_nested_key",
       {{"s.yaml", "name: t\ntiming: {timeout_s: 1, timeout_s: 2}\n"}},
       kRun,
       2,
       "s.yaml:2:[0-9]+: key 'timeout_s' is repeated"});
  add({"duplicate_agent_key",
       {{"s.yaml", Scenario("robot\n    kind: human")}},
       kRun,
       2,
       "s.yaml:7:5: key 'kind' is repeated"});
  add({"duplicate_variant",
       {{"s.yaml", ok + "variants:\n  a: {}\n  a: {}\n"}},
       kRun,
       2,
       "s.yaml:16:3: key 'a' is repeated"});
  add({"duplicate_override_key",
       {{"s.yaml", ok + "variants:\n  a: {timing.timeout_s: 1, timing.timeout_s: 2}\n"}},
       kRun,
       2,
       "s.yaml:15:[0-9]+: key 'timing.timeout_s' is repeated"});
  add({"duplicate_sweep_path",
       {{"s.yaml", ok + "sweep:\n  seed: [1]\n  seed: [2]\n"}},
       kRun,
       2,
       "key 'seed' is repeated"});
  add({"duplicate_baseline_key",
       {{"b.yaml", "scenarios:\n  t: []\n  t: []\n"}},
       "check $D --baseline b.yaml",
       2,
       "b.yaml:3:3: key 't' is repeated"});
  add({"duplicate_in_set",
       {{"s.yaml", ok}},
       kRun + " --set 'timing={timeout_s: 1, timeout_s: 2}'",
       2,
       "--set timing:1:.*key 'timeout_s' is repeated"});
  add({"alias_chain_file", {{"s.yaml", AliasChain(40)}}, kRun, 2, "s.yaml:[0-9]+:[0-9]+: more than 100000 YAML nodes"});
  add({"alias_chain_set",
       {{"s.yaml", ok}},
       kRun + " --set 'timing=" + AliasChain(40, true) + "'",
       2,
       "--set timing:1:[0-9]+: more than 100000 YAML nodes"});
  add({"alias_chain_baseline",
       {{"b.yaml", AliasChain(40)}},
       "check $D --baseline b.yaml",
       2,
       "b.yaml:[0-9]+:[0-9]+: more than 100000"});
  add({"alias_chain_validate", {{"s.yaml", AliasChain(30)}}, "validate s.yaml", 2, "more than 100000 YAML nodes"});
  add({"deep_nesting_file",
       {{"s.yaml", "a: " + Nested(300) + "\n"}},
       kRun,
       2,
       "s.yaml:1:[0-9]+: nested more than 64 levels deep"});
  add({"deep_nesting_set",
       {{"s.yaml", ok}},
       kRun + " --set 'timing=" + Nested(300) + "'",
       2,
       "nested more than 64 levels deep"});
  add({"deep_nesting_baseline",
       {{"b.yaml", "scenarios: " + Nested(100) + "\n"}},
       "check $D --baseline b.yaml",
       2,
       "nested more than 64"});
  add({"deep_block_nesting",
       {{"s.yaml",
         [] {
           std::string s;
           for (int i = 0; i < 80; ++i) s += std::string(2 * i, ' ') + "k:\n";
           return s;
         }()}},
       kRun,
       2,
       "nested more than 64 levels deep"});
  add({"yaml_list_as_key",
       {{"b.yaml", "scenarios:\n  t:\n    - {median: default.x, within: [0, 1], where: {[a]: 1}}\n"}},
       "check $D --baseline b.yaml",
       2,
       "b.yaml:3:[0-9]+: a map key must be plain text, not a list or a map"});
  add({"yaml_null_key", {{"s.yaml", ok + "~: 1\n"}}, kRun, 2, "s.yaml:14:1: a map key must be plain text, not null"});
  add({"yaml_alias_key", {{"s.yaml", "name: &n t\n*n : 1\n"}}, kRun, 2, "s.yaml:2:1: a map key must be plain text"});
  add({"yaml_syntax_error", {{"s.yaml", "name: [t\n"}}, kRun, 2, "s.yaml:[0-9]+:[0-9]+: invalid YAML"});
  add({"yaml_bad_indent", {{"s.yaml", "name: t\n  world: x\n"}}, kRun, 2, "s.yaml:2:[0-9]+: invalid YAML"});
  add({"yaml_empty_file", {{"s.yaml", ""}}, kRun, 2, "expected a scenario map"});
  add({"yaml_list_top", {{"s.yaml", "- a\n- b\n"}}, kRun, 2, "s.yaml:1:1: expected a scenario map"});
  add({"yaml_binary_junk", {{"s.yaml", std::string("\x01\x02\xff\xfe\x00 junk", 11)}}, kRun, 2, "s.yaml"});

  // --- names: one character set, checked at parse time ---
  add({"agent_name_comma",
       {{"s.yaml", Scenario("'a,b'")}},
       kRun,
       2,
       "s.yaml:5:11: agent name 'a,b' must be 1 to 64 characters"});
  add({"agent_name_newline",
       {{"s.yaml", Scenario("\"a\\nb\"")}},
       kRun,
       2,
       "s.yaml:5:11: agent name 'a\\\\x0ab' must be"});
  add({"agent_name_quote", {{"s.yaml", Scenario("'a\"b'")}}, kRun, 2, "s.yaml:5:11: agent name 'a\"b' must be"});
  add({"agent_name_xml", {{"s.yaml", Scenario("'<body name=\"x\"/>'")}}, kRun, 2, "s.yaml:5:11: agent name '<body"});
  add({"agent_name_too_long",
       {{"s.yaml", Scenario(std::string(65, 'r'))}},
       kRun,
       2,
       "s.yaml:5:11: agent name 'r+' must be 1 to 64"});
  add({"agent_name_empty", {{"s.yaml", Scenario("''")}}, kRun, 2, "s.yaml:5:11: agent name '' must be"});
  add({"agent_name_dot", {{"s.yaml", Scenario("r.x")}}, kRun, 2, "agent name 'r.x' must be"});
  add({"agent_name_unicode", {{"s.yaml", Scenario("robøt")}}, kRun, 2, "agent name 'robøt' must be"});
  add({"agent_name_space", {{"s.yaml", Scenario("'my robot'")}}, kRun, 2, "agent name 'my robot' must be"});
  add({"agent_name_slash", {{"s.yaml", Scenario("a/b")}}, kRun, 2, "agent name 'a/b' must be"});
  add({"agent_name_list", {{"s.yaml", Scenario("[a]")}}, kRun, 2, "s.yaml:5:11: expected a string"});
  add({"agent_model_path",
       {{"s.yaml", Scenario("robot\n    model: ../../etc/passwd")}},
       kRun,
       2,
       "s.yaml:6:12: agent model '../../etc/passwd' must be"});
  add({"item_name_comma",
       {{"s.yaml", ok + "items:\n  - {name: 'k,1', kind: knife, position: [1, 1, 0]}\n"}},
       kRun,
       2,
       "s.yaml:15:[0-9]+: item name 'k,1' must be"});
  add({"item_kind_path",
       {{"s.yaml", ok + "items:\n  - {name: k, kind: ../agents/b21, position: [1, 1, 0]}\n"}},
       kRun,
       2,
       "item kind '../agents/b21' must be"});
  add({"item_name_is_agent",
       {{"s.yaml", ok + "items:\n  - {name: robot, kind: knife, position: [1, 1, 0]}\n"}},
       kRun,
       2,
       "item name 'robot' is also an agent's name"});
  add({"item_name_twice",
       {{"s.yaml", ok + "items:\n  - {name: k, kind: knife, position: [1, 1, 0]}\n  - {name: k, kind: fork, position: "
                        "[2, 1, 0]}\n"}},
       kRun,
       2,
       "s.yaml:16:[0-9]+: duplicate item name 'k'"});
  add({"agent_name_twice", {{"s.yaml", Scenario("human")}}, kRun, 2, "s.yaml:10:[0-9]+: duplicate agent name 'human'"});
  add({"variant_name_long",
       {{"s.yaml", ok + "variants:\n  " + std::string(300, 'v') + ": {}\n"}},
       kRun + " --timeseries",
       2,
       "s.yaml:15:3: variant name 'v+' must be 1 to 64"});
  add({"variant_name_slash",
       {{"s.yaml", ok + "variants:\n  'a/b': {}\n"}},
       kRun,
       2,
       "s.yaml:15:3: variant name 'a/b' must be"});
  add({"variant_name_comma", {{"s.yaml", ok + "variants:\n  'a,b': {}\n"}}, kRun, 2, "variant name 'a,b' must be"});

  // --- counts validated before allocation ---
  add({"trials_two_billion",
       {{"s.yaml", ok + "trials: 2000000000\n"}},
       kRun,
       2,
       "s.yaml:14:9: .*more than 1000000 trials"});
  add({"trials_option_two_billion",
       {{"s.yaml", ok}},
       kRun + " --trials 2000000000",
       2,
       "--trials: .*more than 1000000 trials"});
  add({"trials_set_two_billion", {{"s.yaml", ok}}, kRun + " --set trials=2000000000", 2, "more than 1000000 trials"});
  add({"trials_times_configurations",
       {{"s.yaml", ok + "trials: 600000\nvariants: {a: {}, b: {}}\n"}},
       kRun,
       2,
       "2 configuration\\(s\\) x 600000 trials is more than 1000000"});
  add({"trials_zero", {{"s.yaml", ok + "trials: 0\n"}}, kRun, 2, "s.yaml:14:9: trials must be >= 1"});
  add({"trials_negative", {{"s.yaml", ok}}, kRun + " --trials=-3", 2, "--trials: must be >= 1"});
  add({"trials_not_integer", {{"s.yaml", ok + "trials: 1.5\n"}}, kRun, 2, "s.yaml:14:9: expected an integer"});
  add({"trials_huge_integer",
       {{"s.yaml", ok + "trials: 99999999999999999999\n"}},
       kRun,
       2,
       "s.yaml:14:9: expected an integer"});
  add({"sweep_too_many_configurations",
       {{"s.yaml", ok + "sweep:\n  seed: [" +
                       [] {
                         std::string s;
                         for (int i = 0; i < 400; ++i) s.append(i ? "," : "").append(std::to_string(i));
                         return s;
                       }() +
                       "]\n  timing.timeout_s: [" +
                       [] {
                         std::string s;
                         for (int i = 1; i <= 300; ++i) s.append(i > 1 ? "," : "").append(std::to_string(i));
                         return s;
                       }() +
                       "]\n"}},
       kRun,
       2,
       "s.yaml:16:3: the sweep has more than 100000 configurations"});
  add({"jobs_zero", {{"s.yaml", ok}}, "run s.yaml -q --jobs 0 --out $D/out", 2, "--jobs: must be >= 1"});
  add({"shard_out_of_range", {{"s.yaml", ok}}, kRun + " --shard 3/2", 2, "--shard: '3/2' is out of range"});

  // --- numbers: 64-bit seeds, NaN everywhere ---
  add({"seed_above_32_bits", {{"s.yaml", ok + "seed: 4294967296\n"}}, kRun, 0, "", nullptr, [](const std::string& d) {
         EXPECT_EQ(Column(d + "/out/trials.csv", "seed"), "4294967296");
       }});
  add({"seed_max_uint64",
       {{"s.yaml", ok + "seed: 18446744073709551615\n"}},
       kRun,
       0,
       "",
       nullptr,
       [](const std::string& d) { EXPECT_EQ(Column(d + "/out/trials.csv", "seed"), "18446744073709551615"); }});
  add({"seed_option_above_32_bits",
       {{"s.yaml", ok}},
       kRun + " --seed 4294967296",
       0,
       "",
       nullptr,
       [](const std::string& d) { EXPECT_EQ(Column(d + "/out/trials.csv", "seed"), "4294967296"); }});
  add({"seed_past_uint64",
       {{"s.yaml", ok + "seed: 18446744073709551616\n"}},
       kRun,
       2,
       "s.yaml:14:7: expected an integer from 0 to 18446744073709551615"});
  add({"seed_negative", {{"s.yaml", ok + "seed: -1\n"}}, kRun, 2, "s.yaml:14:7: expected an integer from 0"});
  add({"timeout_nan",
       {{"s.yaml", "name: t\ntiming: {timeout_s: .nan}\n"}},
       kRun,
       2,
       "s.yaml:2:21: expected a number, found '.nan'"});
  add({"timeout_inf", {{"s.yaml", "name: t\ntiming: {timeout_s: .inf}\n"}}, kRun, 2, "s.yaml:2:21: expected a number"});
  add({"render_at_nan",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/x.png --at nan",
       2,
       "--at: expected a number from 0"});
  add({"render_at_negative", {{"s.yaml", ok}}, "render s.yaml --out $D/x.png --at -1", 2, "--at"});
  add({"render_fps_nan",
       {{"s.yaml", ok}},
       "render s.yaml --out $D --frames-fps nan",
       2,
       "--frames-fps: expected a number from 0"});
  add({"render_fps_inf",
       {{"s.yaml", ok}},
       "render s.yaml --out $D --frames-fps inf",
       2,
       "--frames-fps: expected a number"});
  add({"render_background_unknown",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/x.png --background black",
       2,
       "--background: unknown background 'black'; expected floor, white or transparent"});
  add({"render_style_unknown",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/x.png --style fancy",
       2,
       "--style: unknown style 'fancy'"});
  add({"render_overlay_unknown",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/x.png --overlay scale,compass",
       2,
       "--overlay: unknown overlay 'compass'"});
  add({"render_msaa_odd", {{"s.yaml", ok}}, "render s.yaml --out $D/x.png --msaa 3", 2, "--msaa: 3 samples"});
  add({"render_trials_zero", {{"s.yaml", ok}}, "render s.yaml --out $D/x.png --trials 0", 2, "--trials: 0"});
  add({"render_crop_perspective",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/x.png --crop --camera perspective",
       2,
       "--crop: only for --camera top"});
  add({"costmap_at_nan",
       {{"s.yaml", ok}},
       "costmap s.yaml --agent robot --out $D/c.png --at nan",
       2,
       "--at: expected a number from 0"});
  add({"costmap_cell_zero",
       {{"s.yaml", ok}},
       "costmap s.yaml --agent robot --out $D/c.png --cell-size 0",
       2,
       "--cell-size: expected a number from 0.01"});
  add({"costmap_cell_tiny",
       {{"s.yaml", ok}},
       "costmap s.yaml --agent robot --out $D/c.png --cell-size 0.0001",
       2,
       "--cell-size: expected a number from 0.01"});
  add({"costmap_cell_nan",
       {{"s.yaml", ok}},
       "costmap s.yaml --agent robot --out $D/c.png --cell-size nan",
       2,
       "--cell-size: expected a number"});

  // --- output directories: finished trials need --resume or --overwrite ---
  add({"rerun_without_flags",
       {{"s.yaml", ok}},
       kRun,
       2,
       "out/trials.csv already holds 1 finished trial\\(s\\); continue them with --resume or replace them with "
       "--overwrite",
       [](const std::string& d) { RunFirst(d, kRun); }});
  add({"rerun_with_overwrite",
       {{"s.yaml", ok}},
       kRun + " --overwrite --set timing.timeout_s=2",
       0,
       "",
       [](const std::string& d) { RunFirst(d, kRun + " --timeseries"); },
       [](const std::string& d) {
         ExpectRows(d + "/out/trials.csv", 1);
         EXPECT_FALSE(fs::exists(d + "/out/timeseries")) << "stale time series of the replaced run";
         EXPECT_EQ(Column(d + "/out/trials.csv", "sim_time_s"), "2");
       }});
  add({"rerun_with_resume",
       {{"s.yaml", ok}},
       kRun + " --resume",
       0,
       "1 resumed",
       [](const std::string& d) { RunFirst(d, kRun), fs::copy_file(d + "/out/trials.csv", d + "/first.csv"); },
       [](const std::string& d) { EXPECT_EQ(Slurp(d + "/out/trials.csv"), Slurp(d + "/first.csv")); }});
  add({"resume_and_overwrite",
       {{"s.yaml", ok}},
       kRun + " --resume --overwrite",
       2,
       "--resume and --overwrite: choose one"});
  add({"out_is_a_file", {{"s.yaml", ok}, {"out", "keep me\n"}}, kRun, 2, "--out: .*out exists and is not a directory"});
  add({"merge_out_is_a_file", {{"f", "keep\n"}}, "merge $D --out $D/f", 2, "--out: .*f exists and is not a directory"});
  add({"reproduce_out_is_a_file",
       {{"f", "keep\n"}},
       "reproduce --ci --no-plots -q --out $D/f",
       2,
       "--out: .*f exists and is not a directory"});
  add({"reproduce_twice_resumes",
       {},
       kReproduce + "1",
       0,
       "e5-lab-crossing: 2 trials",
       [](const std::string& d) {
         RunFirst(d, kReproduce + "1"), fs::copy_file(d + "/r/e5-lab-crossing/trials.csv", d + "/first.csv");
       },
       [](const std::string& d) { EXPECT_EQ(Slurp(d + "/r/e5-lab-crossing/trials.csv"), Slurp(d + "/first.csv")); }});
  add({"reproduce_other_counts_refused",
       {},
       kReproduce + "2",
       2,
       "r/e5-lab-crossing/manifest.yaml: configuration hash [0-9a-f]{16} differs from this run's [0-9a-f]{16} "
       ".*--overwrite",
       [](const std::string& d) { RunFirst(d, kReproduce + "1"); }});
  add({"reproduce_other_counts_overwrite",
       {},
       kReproduce + "2 --overwrite",
       0,
       "e5-lab-crossing: 4 trials",
       [](const std::string& d) { RunFirst(d, kReproduce + "1"); },
       [](const std::string& d) { ExpectRows(d + "/r/e5-lab-crossing/trials.csv", 4); }});
  add({"run_into_empty_directory",
       {{"s.yaml", ok}},
       kRun,
       0,
       "",
       [](const std::string& d) { fs::create_directories(d + "/out"); },
       [](const std::string& d) { ExpectRows(d + "/out/trials.csv", 1); }});
  add({"rerun_damaged_trials", {{"s.yaml", ok}}, kRun, 2, "already holds", [](const std::string& d) {
         RunFirst(d, kRun), std::ofstream(d + "/out/trials.csv", std::ios::app) << "half a ro";
       }});
  add({"resume_after_world_edit",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml")}, {"w.xml", RoomWith("")}},
       kRun + " --resume",
       2,
       "--resume: configuration hash [0-9a-f]{16} of this run differs from [0-9a-f]{16}",
       [](const std::string& d) {
         RunFirst(d, kRun), std::ofstream(d + "/w.xml")
                                << RoomWith("<geom type=\"box\" pos=\"1 1 0.5\" size=\"0.1 0.1 0.5\"/>");
       }});
  add({"resume_after_template_edit",
       {{"s.yaml", Scenario("robot", "models_dir: m\n")}},
       kRun + " --resume",
       2,
       "--resume: configuration hash",
       [](const std::string& d) {
         fs::copy(test::SourceDir() + "/models", d + "/m", fs::copy_options::recursive);
         RunFirst(d, kRun);
         std::ofstream(d + "/m/agents/human.xml", std::ios::app) << "<!-- edited -->\n";
       }});
  add({"resume_after_include_edit",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml")},
        {"w.xml", RoomWith("<include file=\"inc.xml\"/>")},
        {"inc.xml", "<mujoco><geom type=\"box\" pos=\"1 1 0.5\" size=\"0.1 0.1 0.5\"/></mujoco>"}},
       kRun + " --resume",
       2,
       "--resume: configuration hash",
       [](const std::string& d) {
         RunFirst(d, kRun), std::ofstream(d + "/inc.xml")
                                << "<mujoco><geom type=\"box\" pos=\"1 1.2 0.5\" size=\"0.1 0.1 0.5\"/></mujoco>";
       }});

  // --- overrides ---
  add({"variant_adds_unknown_key",
       {{"s.yaml", ok + "variants:\n  a: {timing.bogus: 1}\n"}},
       kRun,
       2,
       "s.yaml:15:[0-9]+: unknown key 'bogus'; expected one of: .* \\[variant 'a'\\]"});
  add({"set_unknown_path",
       {{"s.yaml", ok}},
       kRun + " --set agents.robt.goal=robot_start",
       2,
       "--set 'agents.robt.goal': no element named 'robt'"});
  add({"set_empty_segment",
       {{"s.yaml", ok}},
       kRun + " --set timing..timeout_s=1",
       2,
       "empty segment in the dotted path"});
  add({"set_without_value", {{"s.yaml", ok}}, kRun + " --set timing.timeout_s", 2, "expected path=value"});
  add({"set_overlaps_sweep",
       {{"s.yaml", ok + "sweep:\n  timing.timeout_s: [1, 2]\n"}},
       kRun + " --set timing.timeout_s=3",
       2,
       "overlaps the sweep parameter"});

  // --- worlds ---
  add({"include_beside_world",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "worlds/w.xml")},
        {"worlds/w.xml", RoomWith("<include file=\"inc.xml\"/>")},
        {"worlds/inc.xml", "<mujoco><geom type=\"box\" pos=\"1 1 0.5\" size=\"0.1 0.1 0.5\"/></mujoco>"}},
       kRun,
       0,
       "",
       nullptr,
       [](const std::string& d) { ExpectRows(d + "/out/trials.csv", 1); }});
  add({"include_missing",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml")},
        {"w.xml", RoomWith("<include file=\"nope.xml\"/>")}},
       kRun,
       2,
       "nope.xml: cannot read included MJCF file: No such file"});
  add({"include_twice",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml")},
        {"w.xml", RoomWith("<include file=\"inc.xml\"/><include file=\"inc.xml\"/>")},
        {"inc.xml", "<mujoco></mujoco>"}},
       kRun,
       2,
       "inc.xml' is included more than once"});
  add({"include_no_root",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml")},
        {"w.xml", RoomWith("<include file=\"inc.xml\"/>")},
        {"inc.xml", "<geom/>"}},
       kRun,
       2,
       "included file '.*inc.xml' has no <mujoco>"});
  add({"world_no_worldbody",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml")}, {"w.xml", "<mujoco/>"}},
       kRun,
       2,
       "w.xml: no <worldbody> section"});
  add({"world_bad_xml",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml")}, {"w.xml", RoomWith("<geom type=\"box\"")}},
       kRun,
       2,
       "MJCF error"});
  add({"robot_start_in_wall",
       {{"s.yaml", Scenario("robot", "", "$W/crossing_room.xml", "[-1.05, 2.25]")}},
       kRun,
       2,
       "s.yaml:7:12: the start \\(-1.05, 2.25\\) of robot 'robot' is inside static geometry"});
  add({"goal_enclosed_by_walls",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml")}, {"w.xml", RoomWith(kBoxAroundGoal)}},
       kRun,
       0,
       "1 no_path",
       nullptr,
       [](const std::string& d) {
         const std::string csv = d + "/out/trials.csv";
         ExpectRows(csv, 1);
         EXPECT_EQ(Column(csv, "outcome"), "no_path");
         EXPECT_EQ(Column(csv, "sim_time_s"), "0");
         EXPECT_EQ(Column(csv, "message"),
                   "robot 'robot' cannot reach goal 0 'robot_goal' (3.50, 2.40): static geometry encloses it or its "
                   "start (0.00, 2.40)");
       }});
  add({"start_enclosed_by_walls",
       {{"s.yaml", Scenario("robot", "models_dir: $M\n", "w.xml", "[3.5, 2.4]", "[0, 2.4]")},
        {"w.xml", RoomWith(kBoxAroundGoal)}},
       kRun,
       0,
       "1 no_path",
       nullptr,
       [](const std::string& d) { EXPECT_EQ(Column(d + "/out/trials.csv", "outcome"), "no_path"); }});

  // --- check ---
  add({"check_order_double_operator",
       {{"b.yaml", "scenarios:\n  t:\n    - {order: a.x << b.x}\n"}},
       "check $D --baseline b.yaml",
       2,
       "b.yaml:3:[0-9]+: 'a.x << b.x': one comparison per check"});
  add({"check_variant_name",
       {{"b.yaml", "scenarios:\n  t:\n    - {median: 'a b.x', within: [0, 1]}\n"}},
       "check $D --baseline b.yaml",
       2,
       "b.yaml:3:[0-9]+: .*variant 'a b' is not a variant name"});
  add({"check_column_chars",
       {{"b.yaml", "scenarios:\n  t:\n    - {median: 'a.x\"y', within: [0, 1]}\n"}},
       "check $D --baseline b.yaml",
       2,
       "a column name is made of"});

  // --- issue 30, security: the scenario name is a name; links in the results page ---
  add({"scenario_name_escapes_results",
       {{"s.yaml", "name: ../../x\n" + ok.substr(ok.find('\n') + 1)}},
       "run s.yaml -q -j1",
       2,
       "s.yaml:1:7: scenario name '../../x' must be 1 to 64 characters",
       nullptr,
       [](const std::string& d) {
         EXPECT_FALSE(fs::exists(fs::path(d).parent_path() / "x")) << "written outside results/";
         EXPECT_FALSE(fs::exists(d + "/results"));
       }});
  add({"scenario_name_escapes_with_overwrite",
       {{"s.yaml", "name: ../../x\n" + ok.substr(ok.find('\n') + 1)}},
       "run s.yaml -q -j1 --overwrite --timeseries",
       2,
       "scenario name '../../x' must be"});
  add({"scenario_name_million_characters",
       {{"s.yaml", "name: " + std::string(1000000, 'n') + "\n" + ok.substr(ok.find('\n') + 1)}},
       kRun,
       2,
       "s.yaml:1:7: scenario name 'n{80}' must be 1 to 64"});
  add({"scenario_name_ansi_escape",
       {{"s.yaml", "name: \"\\e[31mred\"\n" + ok.substr(ok.find('\n') + 1)}},
       kRun,
       2,
       "scenario name '\\\\x1b\\[31mred' must be"});
  add({"scenario_name_from_stem",
       {{"a b.yaml", ok.substr(ok.find('\n') + 1)}},
       "run 'a b.yaml' -q -j1",
       2,
       "a b.yaml:.*scenario name 'a b' must be .*it is the file's stem: set `name:`"});
  add({"scenario_name_dotdot_stem",
       {{"...yaml", ok.substr(ok.find('\n') + 1)}},
       "run ...yaml -q -j1",
       2,
       "scenario name '..' must be"});
  add({"scenario_name_set", {{"s.yaml", ok}}, kRun + " --set name=../x", 2, "scenario name '../x' must be"});
  add({"report_javascript_link",
       {{"r/REPORT.md",
         "# R\n\n[run me](javascript:alert(1)) [tab](JaVa\tScRiPt:alert(2)) ![i](data:text/html,x) "
         "[up](//evil.example/x) [ok](e1/trials.csv) [web](https://example.org/a)\n"}},
       "view $D/r",
       0,
       "index.html",
       [](const std::string& d) {
         std::ofstream(d + "/s.yaml") << Expand(Scenario(), d);
         RunFirst(d, "run s.yaml -q -j1 --out $D/r/e1");
       },
       [](const std::string& d) {
         ASSERT_TRUE(fs::exists(d + "/r/index.html"));
         if (std::system("command -v node >/dev/null 2>&1") != 0) return;  // the page's check, run by node
         std::ofstream(d + "/check.js")
             << "const html = require('fs').readFileSync(process.argv[2], 'utf8');\n"
                "const src = html.slice(html.indexOf('function safeUrl'), html.indexOf('function inline('));\n"
                "const safeUrl = eval('(' + src + ')');\n"
                "const bad = ['javascript:alert(1)', 'JaVa\\tScRiPt:alert(2)', ' javascript:x', 'data:text/html,x', "
                "'vbscript:x', '//evil.example/x'];\n"
                "const good = ['e1/trials.csv', 'plots/a.png', '#top', 'https://example.org/a', 'http://x', "
                "'file:///tmp/x'];\n"
                "for (const u of bad) if (safeUrl(u) !== null) { console.log('allowed ' + u); process.exit(1); }\n"
                "for (const u of good) if (safeUrl(u) !== u) { console.log('refused ' + u); process.exit(1); }\n";
         EXPECT_EQ(std::system(("node " + d + "/check.js " + d + "/r/index.html").c_str()), 0);
       }});

  // --- issue 30, processes: nothing a planner starts outlives its trial or hrisim ---
  add({"planner_forks_a_child",
       {{"s.yaml", WithController(kExternal, "trials: 2\n")}, {"p.py", PythonPlanner(kForkSleeper)}},
       kRun,
       0,
       "2 timeout",
       nullptr,
       [](const std::string& d) { ExpectNoLeftovers(d, 1); }});
  add({"planner_forks_a_child_and_exits",
       {{"s.yaml", WithController(kExternal, "trials: 2\n")},
        {"p.py", "import os, sys, time\n" + kForkSleeper + "sys.exit(3)\n"}},
       kRun,
       1,
       "2 error",
       nullptr,
       [](const std::string& d) {
         ExpectNoLeftovers(d, 2);  // a fresh process per failed trial, each child ended with it
         EXPECT_NE(Column(d + "/out/trials.csv", "message").find("exited with status 3"), std::string::npos);
       }});
  add({"plugin_calls_exit",
       {{"s.yaml", WithController(HostilePlugin(1, 30), "trials: 3\n")}},
       kRun,
       1,
       "called exit\\(0\\) before the command finished; the run is incomplete",
       nullptr,
       [](const std::string& d) {
         ExpectRows(d + "/out/trials.csv", 1);  // the first trial, finished and saved
         EXPECT_NE(Slurp(d + "/out/manifest.yaml").find("complete: false"), std::string::npos);
       }});
  add({"plugin_calls__exit",
       {{"s.yaml", WithController(HostilePlugin(2, 30), "trials: 3\n")}},
       kRun,
       5,  // README "Exit status": _exit ends hrisim with the plugin's status, no handler runs
       "",
       nullptr,
       [](const std::string& d) {
         ExpectRows(d + "/out/trials.csv", 1);
         EXPECT_NE(Slurp(d + "/out/manifest.yaml").find("complete: false"), std::string::npos);
       }});

  // --- issue 30, bad input: far off the map, seeds, outputs, bytes, commands, files ---
  add({"start_far_off_the_map",
       {{"s.yaml", Scenario("robot", "", "$W/crossing_room.xml", "[1000, -1000]")}},
       "validate s.yaml",
       2,
       "s.yaml:7:12: robot 'robot' starts at \\(1000.00, -1000.00\\): its start and goals span 100[0-9] m x 100[0-9] m "
       "with the world's static geometry; they must fit in 4000000 cells of 0.1 m",
       StampTime,
       [](const std::string& d) { ExpectQuick(d, 20); }});
  add({"goal_far_off_the_map",
       {{"s.yaml", Scenario("robot", "", "$W/crossing_room.xml", "robot_start", "[-5000, 3000]")}},
       kRun,
       2,
       "robot 'robot' starts at \\(0.00, 2.40\\): its start and goals span 500[0-9] m x 300[0-9] m",
       StampTime,
       [](const std::string& d) { ExpectQuick(d, 20); }});
  add({"goal_far_along_one_axis",  // 5 km x 8 m: 4,000,000 cells at most, searched in well under a second
       {{"s.yaml", Scenario("robot", "", "$W/crossing_room.xml", "robot_start", "[-4900, 3]")}},
       kRun,
       0,
       "",
       StampTime,
       [](const std::string& d) { ExpectQuick(d, 30), ExpectRows(d + "/out/trials.csv", 1); }});
  add({"start_off_the_map_but_near",
       {{"s.yaml", Scenario("robot", "", "$W/crossing_room.xml", "[30, 2.4]", "[32, 2.4]")}},
       kRun,
       0,
       "",
       nullptr,
       [](const std::string& d) { ExpectRows(d + "/out/trials.csv", 1); }});
  add({"validate_many_configurations_progress",  // ≈ 2 ms a configuration: seconds
       {{"s.yaml", ok + "sweep:\n  timing.timeout_s: [" +
                       [] {
                         std::string s;
                         for (int i = 0; i < 3000; ++i) s.append(i ? "," : "").append(std::to_string(1 + i));
                         return s;
                       }() +
                       "]\n"}},
       "validate s.yaml",
       0,
       "parsed 3000 of 3000 configurations \\([0-9]+ s\\)"});
  add({"seed_option_negative",
       {{"s.yaml", ok}},
       kRun + " --seed -1",
       2,
       "--seed: expected an integer from 0 to 18446744073709551615, got '-1'"});
  add({"seed_option_negative_equals", {{"s.yaml", ok}}, kRun + " --seed=-3", 2, "--seed: expected an integer from 0"});
  add({"seed_option_past_uint64",
       {{"s.yaml", ok}},
       kRun + " --seed 18446744073709551616",
       2,
       "--seed: expected an integer from 0"});
  add({"seed_option_float", {{"s.yaml", ok}}, kRun + " --seed 1e3", 2, "--seed: expected an integer from 0"});
  add({"seed_option_plus", {{"s.yaml", ok}}, kRun + " --seed +5", 2, "--seed: expected an integer from 0"});
  add({"validate_seed_negative", {{"s.yaml", ok}}, "validate s.yaml --seed -1", 2, "--seed: expected an integer"});
  add({"render_seed_negative",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/x.png --seed -1",
       2,
       "--seed: expected an integer"});
  add({"costmap_seed_negative",
       {{"s.yaml", ok}},
       "costmap s.yaml --agent robot --out $D/c.png --seed -1",
       2,
       "--seed: expected an integer"});
  add({"seed_option_max",
       {{"s.yaml", ok}},
       kRun + " --seed 18446744073709551615",
       0,
       "",
       nullptr,
       [](const std::string& d) { EXPECT_EQ(Column(d + "/out/trials.csv", "seed"), "18446744073709551615"); }});
  add({"render_out_existing_directory",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/d",
       2,
       "--out: '.*d' is a directory; without --frames-fps it names the PNG",
       [](const std::string& d) { fs::create_directories(d + "/d"); }});
  add({"costmap_out_existing_directory",
       {{"s.yaml", ok}},
       "costmap s.yaml --agent robot --at 0 --out $D/d",
       2,
       "--out: '.*d' is a directory",
       [](const std::string& d) { fs::create_directories(d + "/d"); }});
  add({"render_frames_out_is_a_file",
       {{"s.yaml", ok}, {"f", "x"}},
       "render s.yaml --out $D/f --frames-fps 5",
       2,
       "--out: with --frames-fps, '.*f' names the frames' directory, but it is a file"});
  add({"render_video_extension",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/frames --frames-fps 5 --video $D/v.avi",
       2,
       "--video: '.*v.avi' must end in .mp4 or .gif"});
  add({"planner_invalid_utf8",
       {{"s.yaml", WithController(kExternal)},
        {"p.py", "import sys, os\nos.write(2, b'bad bytes \\xff\\xfe\\xc3( end\\n')\nsys.exit(3)\n"}},
       kRun,
       1,
       "1 error",
       nullptr,
       [](const std::string& d) {
         const std::string m = StrictUtf8Message(d + "/out/trials.csv");
         EXPECT_NE(m.find("bad bytes \\ufffd\\ufffd\\ufffd( end"), std::string::npos) << m;
       }});
  add({"planner_error_reply_invalid_utf8",
       {{"s.yaml", WithController(kExternal)},
        {"p.py", PythonPlanner("", "b'{\"type\":\"error\",\"message\":\"\\xe9t\\xe9\"}'")}},
       kRun,
       1,
       "1 error",
       nullptr,
       [](const std::string& d) { EXPECT_NE(StrictUtf8Message(d + "/out/trials.csv"), ""); }});
  add({"variant_option_ansi_escape",
       {{"s.yaml", ok}},
       "render s.yaml --out $D/x.png --variant \"$(printf '\\033[31mred')\"",
       2,
       "--variant: no variant '\\\\x1b\\[31mred'"});
  add({"agent_option_ansi_escape",
       {{"s.yaml", ok}},
       "costmap s.yaml --at 0 --out $D/c.png --agent \"$(printf '\\033[2J')\"",
       2,
       "--agent: no agent '\\\\x1b\\[2J'"});
  add({"only_option_ansi_escape",
       {},
       "reproduce --ci --no-plots -q --out $D/r --only \"$(printf '\\033[2J')\"",
       2,
       "--only: unknown experiment '\\\\x1b\\[2J'"});
  add({"unknown_kind_ansi_escape",
       {{"s.yaml",
         [ok] {
           std::string s = ok;
           Replace(&s, "kind: robot", "kind: \"\\e[2Jx\"");
           return s;
         }()}},
       kRun,
       2,
       "s.yaml:6:11: unknown kind '\\\\x1b\\[2Jx'; expected robot or human"});
  add({"option_ansi_escape", {{"s.yaml", ok}}, kRun + " \"--bogus$(printf '\\033')[2J\"", 2, "--bogus\\\\x1b\\[2J"});
  add({"number_value_ansi_escape",
       {{"s.yaml", "name: t\ntiming: {timeout_s: \"\\e[2J\"}\n"}},
       kRun,
       2,
       "s.yaml:2:21: expected a number, found '\\\\x1b\\[2J'"});
  add({"plugin_absurd_path",
       {{"s.yaml", WithController(HostilePlugin(3, 1))}},
       kRun,
       1,
       "1 error",
       nullptr,
       [](const std::string& d) {
         const std::string m = Column(d + "/out/trials.csv", "message");
         EXPECT_NE(m.find("a path point (1e+300, -1e+300) is more than 10000 m from the robot"), std::string::npos)
             << m;
         EXPECT_EQ(m.find("bad ctrl"), std::string::npos) << m;
       }});
  add({"external_absurd_path",
       {{"s.yaml", WithController(kExternal)},
        {"p.py", PythonPlanner("", "b'{\"type\":\"path\",\"path\":[[1e300,-1e300]]}'")}},
       kRun,
       1,
       "1 error",
       nullptr,
       [](const std::string& d) {
         const std::string m = Column(d + "/out/trials.csv", "message");
         EXPECT_NE(m.find("is more than 10000 m from the robot"), std::string::npos) << m;
         EXPECT_EQ(m.find("bad ctrl"), std::string::npos) << m;
       }});
  add({"person_start_in_wall",
       {{"s.yaml",
         [ok] {
           std::string s = ok;
           Replace(&s, "start: human_start", "start: [-1.05, 2.25]");
           // A scripted person's positions are prescribed (not checked); a walking model's are.
           Replace(&s, "behaviour: {type: script, steps: [{move_to: human_goal, speed_mps: 0.2}]}",
                   "behaviour: {type: social_force, goal: human_goal}");
           return s;
         }()}},
       kRun,
       2,
       "s.yaml:12:12: the start \\(-1.05, 2.25\\) of person 'human' is [0-9.]+ m from static geometry"});
  add({"person_goal_in_wall",
       {{"s.yaml",
         [ok] {
           std::string s = ok;
           Replace(&s, "behaviour: {type: script, steps: [{move_to: human_goal, speed_mps: 0.2}]}",
                   "behaviour: {type: orca, goal: [-1.05, 2.25]}");
           return s;
         }()}},
       kRun,
       2,
       "the point \\(-1.05, 2.25\\) of person 'human' is [0-9.]+ m from static geometry"});
  add({"plugin_library_dev_zero",
       {{"s.yaml", WithController("{type: plugin, library: /dev/zero}")}},
       kRun,
       2,
       "s.yaml:9:[0-9]+: plugin library /dev/zero: not a regular file \\(a device, FIFO or socket\\)"});
  add({"plugin_library_directory",
       {{"s.yaml", WithController("{type: plugin, library: lib}")}},
       kRun,
       2,
       "plugin library .*lib: it is a directory",
       [](const std::string& d) { fs::create_directories(d + "/lib"); }});
  add({"plugin_library_missing",
       {{"s.yaml", WithController("{type: plugin, library: nope.so}")}},
       kRun,
       2,
       "plugin library .*nope.so not found"});
  add({"external_working_directory_is_a_file",
       {{"s.yaml", WithController("{type: external, command: [python3, p.py], working_directory: s.yaml}")}},
       kRun,
       2,
       "working directory .*s.yaml: it is not a directory"});
  add({"external_working_directory_missing",
       {{"s.yaml", WithController("{type: external, command: [python3, p.py], working_directory: nope}")}},
       kRun,
       2,
       "working directory .*nope does not exist"});

  // --- faults: a failed write ends the run with exit 1, finished trials kept ---
  add({"timeseries_write_fails",
       {{"s.yaml", ok + "trials: 3\n"}},
       kRun + " --timeseries",
       1,
       "timeseries/default_0_1.csv.tmp: cannot open for writing: Is a directory; 2 of 2 finished trial\\(s\\) are in "
       ".*trials.csv",
       [](const std::string& d) { fs::create_directories(d + "/out/timeseries/default_0_1.csv.tmp/x"); },
       [](const std::string& d) {
         const int rows = PythonCsvRows(d + "/out/trials.csv");
         EXPECT_GE(rows, 2) << "the trial whose time series failed is recorded";
         EXPECT_TRUE(fs::exists(d + "/out/timeseries/default_0_0.csv"));
       }});
  add({"render_write_fails",
       {{"s.yaml", ok}},
       kRun + " --render",
       1,
       "default_0_0.png",
       [](const std::string& d) { fs::create_directories(d + "/out/renders/default_0_0.png.tmp/x"); },
       [](const std::string& d) {
         ExpectRows(d + "/out/trials.csv", 1);
         EXPECT_FALSE(fs::exists(d + "/out/renders/default_0_0.png")) << "no PNG under its final name";
       }});
  add({"summary_write_fails",
       {{"s.yaml", ok + "trials: 2\n"}},
       kRun,
       1,
       "summary.csv.tmp: cannot open for writing",
       [](const std::string& d) { fs::create_directories(d + "/out/summary.csv.tmp/x"); },
       [](const std::string& d) { ExpectRows(d + "/out/trials.csv", 2); }});
  add({"trials_write_fails_at_start",
       {{"s.yaml", ok}},
       kRun,
       1,
       "trials.csv.tmp: cannot open for writing",
       [](const std::string& d) { fs::create_directories(d + "/out/trials.csv.tmp/x"); },
       [](const std::string& d) { EXPECT_FALSE(fs::exists(d + "/out/trials.csv")); }});
  add({"manifest_write_fails",
       {{"s.yaml", ok}},
       kRun,
       1,
       "manifest.yaml.tmp: cannot open for writing",
       [](const std::string& d) { fs::create_directories(d + "/out/manifest.yaml.tmp/x"); },
       nullptr});
  return c;
}

class Hostile : public ::testing::TestWithParam<Case> {};

TEST_P(Hostile, ExitStatusMessageAndDisk) {
  const Case& k = GetParam();
  const std::string dir = test::TempDir();
  for (const auto& [name, text] : k.files) {
    fs::create_directories(fs::path(dir / fs::path(name)).parent_path());
    std::ofstream(dir + "/" + name, std::ios::binary) << Expand(text, dir);
  }
  if (k.setup) k.setup(dir);
  const auto before = Snapshot(dir);
  const CliRun r = Hrisim(Expand(k.args, dir), dir);
  EXPECT_EQ(r.status, k.status) << k.args << "\n" << r.output;
  if (!k.message.empty()) {
    EXPECT_TRUE(std::regex_search(r.output, std::regex(k.message))) << "expected /" << k.message << "/ in:\n"
                                                                    << r.output;
  }
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << "a raw escape reached the terminal:\n" << r.output;
  if (k.status == 2) {
    EXPECT_EQ(Snapshot(dir), before) << "bad input must write nothing";
  }
  if (k.check) k.check(dir);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, Hostile, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(Hostile, HasAtLeastEightyCases) { EXPECT_GE(Cases().size(), 80u); }

// A planner that ignores end of input and SIGTERM outlived a SIGKILLed hrisim (issue 30): it is
// started with PR_SET_PDEATHSIG, so the kernel ends it with hrisim. Exit status: the signal's.
TEST(PlannerProcess, DiesWithSigkilledHrisim) {
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/s.yaml") << Expand(
      // Simulated time far beyond what 4 s of wall time reach, however fast the steps run: the
      // trial must still be running when hrisim is killed.
      WithController(kExternal, "timing: {timeout_s: 360000, deadlock_window_s: 300000}\n"), dir);
  std::string s = Slurp(dir + "/s.yaml");
  Replace(&s, "timing: {timeout_s: 1}\n", "");
  std::ofstream(dir + "/s.yaml") << s;
  std::ofstream(dir + "/p.py") << PythonPlanner(
      "signal.signal(signal.SIGTERM, signal.SIG_IGN)\n"
      "open(os.path.join(sys.argv[1], 'pids'), 'a').write('%d\\n' % os.getpid())\n",
      R"(b'{"type":"command","v_mps":0.0,"omega_radps":0}')");
  const std::string cmd = "cd " + dir + " && timeout -s KILL 4 " + std::string(HRISIM_BINARY) +
                          " run s.yaml -q -j1 --out " + dir + "/out >" + dir + "/log 2>&1";
  const int st = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 137) << "timeout -s KILL: " << st << "\n" << Slurp(dir + "/log");
  ExpectNoLeftovers(dir, 1);
  fs::remove_all(dir);
}

// The disk filling up while workers run (the crash of issue #11: std::terminate from the
// periodic trials.csv save): exit 1 with the system's reason, no terminate, and the last
// complete trials.csv holds exactly the finished trials the message counts.
TEST(FullDisk, RunEndsWithExitOneAndKeepsFinishedTrials) {
  const std::string dir = test::TempDir();
  const std::string mnt = dir + "/small";
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=600k tmpfs " + mnt + " 2>/dev/null").c_str()) != 0) {
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root and CAP_SYS_ADMIN); the full-disk case is not run";
  }
  std::ofstream(dir + "/s.yaml") << Expand(Scenario("robot", "trials: 400\n"), dir);
  const CliRun r = Hrisim("run s.yaml -q -j2 --timeseries --set timing.timeout_s=4 --out " + mnt + "/out", dir);
  const std::string csv = mnt + "/out/trials.csv";
  const int rows = fs::exists(csv) ? PythonCsvRows(csv) : 0;
  std::smatch m;
  const bool counted = std::regex_search(r.output, m, std::regex("(\\d+) of (\\d+) finished trial"));
  std::system(("umount " + mnt).c_str());
  fs::remove_all(dir);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  EXPECT_GE(rows, 0) << "trials.csv must stay readable";
  ASSERT_TRUE(counted) << r.output;
  EXPECT_EQ(rows, std::stoi(m[1].str())) << r.output;
}

}  // namespace
}  // namespace hrisim
