// `controller: {type: external, command: [python3, my_planner.py], ...}`: a planner in another
// process, spoken to in JSON lines over its stdin and stdout (protocol v1, docs/external-planners.md,
// docs/protocol/hrisim-planner-v1.schema.json). One process per worker thread and command: started
// at its first trial (hello / hello: the protocol version), told when each trial starts (reset with
// the trial's seed, the robot, its goals and limits, the static map; it answers ready) and ends,
// and asked once per control step, in lockstep. A process that failed is killed and reaped, and
// the next trial starts a fresh one.
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "agents/robot_controllers/foreign_controller.h"
#include "common/io.h"
#include "common/subprocess.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = ChildProcess::Clock;

constexpr int kProtocolVersion = 1;
constexpr const char* kProtocolName = "hrisim-planner";

struct ExternalConfig {
  ForeignConfig foreign;
  // Machine-dependent, so generous: a step of a Python policy takes well under 1 ms here; the
  // limit only catches a planner that hangs. Start: the interpreter and its imports on a loaded
  // machine; it also bounds each reset (the planner may precompute from the map).
  double step_timeout_s = 5.0;
  double start_timeout_s = 30.0;
  std::string working_directory;  // "" = the scenario file's directory
};

const ParamTable<ExternalConfig>& ExternalParamTable() {
  using C = ExternalConfig;
  static const ParamTable<C> table = [] {
    std::vector<Param<C>> p{
        ParamComponent<C>("command", "(required)", "the planner's command line, a list: [python3, my_planner.py, ...]"),
        ParamComponent<C>("config", "{}", "any map, passed to the planner in the hello message"),
        ParamField("working_directory", &C::working_directory, "",
                   "where the command runs, relative to the scenario file (default: its directory)"),
        ParamField("step_timeout_s", &C::step_timeout_s, "s", "an answer later than this ends the trial as error"),
        ParamField("start_timeout_s", &C::start_timeout_s, "s", "limit for the hello and for each reset's ready"),
    };
    for (const Param<ForeignConfig>& f : ForeignParams()) p.push_back(LiftForeignParam(f, &C::foreign));
    return ParamTable<C>(std::move(p));
  }();
  return table;
}

json PoseJson(const Pose2& p) { return json::array({p.x_m, p.y_m, p.yaw_rad}); }
json VecJson(const Vec2& v) { return json::array({v.x(), v.y()}); }

json LimitsJson(const RobotLimits& l) {
  return {{"max_speed_mps", l.max_speed_mps},
          {"max_accel_mps2", l.max_accel_mps2},
          {"max_turn_rate_radps", l.max_turn_rate_radps},
          {"max_turn_accel_radps2", l.max_turn_accel_radps2}};
}

// Row-major from the origin cell, one character per cell ('1' = set): compact, and Python reads
// it without any library.
std::string CellString(const std::vector<uint8_t>& cells) {
  std::string s(cells.size(), '0');
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (cells[k]) s[k] = '1';
  return s;
}

json MapJson(const OccupancyGrid* g) {
  if (!g) return nullptr;
  return {
      {"cell_size_m", g->cell_size_m}, {"origin", VecJson(g->origin_m)},      {"width", g->width},
      {"height", g->height},           {"occupied", CellString(g->occupied)}, {"obstacle", CellString(g->obstacle)}};
}

// One planner process and whether it has said hello.
struct Session {
  std::unique_ptr<ChildProcess> process;
  bool greeted = false;
};

// The idle sessions of this worker thread, by command (+ directory + config): reused trial
// after trial, stopped (stdin closed, then killed, always reaped) when the thread ends.
std::map<std::string, std::vector<std::unique_ptr<Session>>>& IdleSessions() {
  thread_local std::map<std::string, std::vector<std::unique_ptr<Session>>> sessions;
  return sessions;
}

struct ExternalShared {
  std::vector<std::string> command;
  std::string working_directory;
  std::string display;  // the command as written, for messages
  std::string hello;    // the hello line (with config)
  std::string key;      // IdleSessions' key
  double step_timeout_s = 0, start_timeout_s = 0;
};

[[noreturn]] void Malformed(const std::string& what) { throw std::runtime_error("malformed reply: " + what); }

double Number(const json& reply, const char* key) {
  const auto it = reply.find(key);
  if (it == reply.end()) Malformed(fmt::format("missing '{}'", key));
  if (!it->is_number()) Malformed(fmt::format("'{}' must be a number, got {}", key, it->dump()));
  return it->get<double>();  // 1e999 arrives as inf: the controller refuses it
}

// A planner's line as a JSON object of type `want` ("" = any but error), or an error naming
// `what` (the message it answers).
json ParseReply(const std::string& line, const std::string& want, const std::string& what) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error& e) {
    const bool nan = line.find("NaN") != std::string::npos || line.find("Infinity") != std::string::npos;
    Malformed(fmt::format("the answer to {} is not JSON{}: {} (line: {})", what,
                          nan ? " (NaN and Infinity are not JSON numbers; a planner must not send them)" : "", e.what(),
                          line.substr(0, 200)));
  } catch (const json::exception& e) {  // 1e999: out of a double's range
    Malformed(fmt::format("the answer to {} holds a number that is not a finite double: {} (line: {})", what, e.what(),
                          line.substr(0, 200)));
  }
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    Malformed(
        fmt::format("the answer to {} must be an object with a string 'type'; got {}", what, line.substr(0, 200)));
  const std::string type = j["type"].get<std::string>();
  if (type == "error")
    throw std::runtime_error(fmt::format("the planner reported an error in answer to {}: {}", what,
                                         !j.contains("message")     ? "(no message)"
                                         : j["message"].is_string() ? j["message"].get<std::string>()
                                                                    : j["message"].dump()));
  if (!want.empty() && type != want)
    Malformed(fmt::format("expected '{}' in answer to {}, got '{}'", want, what, type));
  return j;
}

// A step's answer: a velocity command or a path (docs/external-planners.md).
// `points`, a list of [x, y] (`what` names it in the error).
std::vector<Vec2> Points(const json& points, const char* what) {
  if (!points.is_array()) Malformed(fmt::format("{} must be a list of [x, y], got {}", what, points.dump()));
  std::vector<Vec2> out;
  out.reserve(std::min<std::size_t>(points.size(), kMaxIntentPoints + 1));
  for (const json& q : points) {
    if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number())
      Malformed(fmt::format("a point of {} must be [x, y] (numbers), got {}", what, q.dump()));
    out.emplace_back(q[0].get<double>(), q[1].get<double>());
  }
  return out;
}

// The optional "intent": {"path": [[x, y], ...], "predictions": [[[x, y], ...], ...], "text": "..."}
// (docs/external-planners.md#intent); every key optional, others ignored.
AgentIntent Intent(const json& intent) {
  if (!intent.is_object()) Malformed(fmt::format("'intent' must be an object, got {}", intent.dump().substr(0, 200)));
  AgentIntent out;
  if (const auto it = intent.find("path"); it != intent.end()) out.path_m = Points(*it, "'intent.path'");
  if (const auto it = intent.find("predictions"); it != intent.end()) {
    if (!it->is_array()) Malformed("'intent.predictions' must be a list of tracks, each a list of [x, y]");
    for (const json& track : *it) out.predictions_m.push_back(Points(track, "a track of 'intent.predictions'"));
  }
  if (const auto it = intent.find("text"); it != intent.end()) {
    if (!it->is_string()) Malformed(fmt::format("'intent.text' must be a string, got {}", it->dump().substr(0, 200)));
    out.text = it->get<std::string>();
  }
  return out;
}

ForeignReply StepReply(const json& reply) {
  ForeignReply r;
  const std::string type = reply["type"].get<std::string>();
  if (type == "command") {
    r.v_mps = Number(reply, "v_mps");
    r.omega_radps = Number(reply, "omega_radps");
  } else if (type == "path") {
    const auto it = reply.find("path");
    if (it == reply.end() || !it->is_array()) Malformed("a path reply needs 'path', a list of [x, y]");
    r.has_path = true;
    r.path_m = Points(*it, "'path'");
  } else {
    Malformed(fmt::format("expected a reply of type 'command' or 'path', got '{}'", type));
  }
  if (const auto it = reply.find("intent"); it != reply.end() && !it->is_null()) {
    r.has_intent = true;
    r.intent = Intent(*it);
  }
  return r;
}

class ExternalPlanner : public ForeignPlanner {
 public:
  explicit ExternalPlanner(std::shared_ptr<const ExternalShared> shared) : shared_(std::move(shared)) {}
  ~ExternalPlanner() override { Release(); }

  void Begin(const ForeignTrial& t) override {
    Release();
    std::vector<std::unique_ptr<Session>>& idle = IdleSessions()[shared_->key];
    if (!idle.empty()) {
      session_ = std::move(idle.back());
      idle.pop_back();
    }
    Guard(
        [&] {
          if (!session_) {
            session_ = std::make_unique<Session>();
            session_->process = std::make_unique<ChildProcess>(shared_->command, shared_->working_directory);
          }
          const auto deadline = Clock::now() + Seconds(shared_->start_timeout_s);
          if (!session_->greeted) {
            session_->process->Write(shared_->hello, deadline);
            const json hello = Receive("hello", deadline, "the hello");
            CheckVersion(hello);
            session_->greeted = true;
          }
          json reset = {{"type", "reset"},
                        {"trial", {{"scenario", t.scenario}, {"seed", t.seed}}},
                        {"robot",
                         {{"name", t.robot},
                          {"radius_m", t.radius_m},
                          {"start", PoseJson(t.start)},
                          {"goals", json::array()},
                          {"limits", LimitsJson(t.limits)},
                          {"control_period_s", t.control_period_s}}},
                        {"map", MapJson(t.map)}};
          for (const Pose2& g : t.goals) reset["robot"]["goals"].push_back(PoseJson(g));
          session_->process->Write(reset.dump() + "\n", deadline);
          Receive("ready", deadline, "the reset");
        },
        "at the trial's start");
  }

  ForeignReply Step(const ForeignTrial& t, const ForeignState& s) override {
    ForeignReply r;
    if (!session_) throw std::runtime_error("external planner: no process (the trial did not start)");
    Guard(
        [&] {
          const std::string step = StepLine(t, s);
          const auto deadline = Clock::now() + Seconds(shared_->step_timeout_s);
          session_->process->Write(step, deadline);
          r = StepReply(Receive("", deadline, "step " + std::to_string(s.step)));
        },
        fmt::format("at control step {}", s.step));
    return r;
  }

  void End(std::string_view outcome) override {
    if (!session_) return;
    Guard(
        [&] {
          const json end = {{"type", "end"}, {"outcome", outcome}};
          session_->process->Write(end.dump() + "\n", Clock::now() + Seconds(shared_->step_timeout_s));
        },
        "at the trial's end");
    Release();
  }

 private:
  static Clock::duration Seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  // The step message, written directly (it is the protocol's hot path: a json tree costs more
  // than the planner's own work); the same keys and values as the schema's `step`. Names are
  // hrisim names ([A-Za-z0-9_-]), so nothing needs escaping; "{}" prints a double's shortest
  // round-trip form, which JSON reads back to the same bits.
  std::string StepLine(const ForeignTrial& t, const ForeignState& s) {
    if (limits_.empty()) limits_ = LimitsJson(t.limits).dump();
    std::string out;
    out.reserve(512);
    auto it = std::back_inserter(out);
    auto finite = [](double v) {
      if (!std::isfinite(v)) throw std::runtime_error(fmt::format("cannot send a non-finite state value ({})", v));
      return v;
    };
    const Pose2& g = t.goals[s.goal_index];
    fmt::format_to(
        it,
        R"({{"type":"step","step":{},"t_s":{},"robot":{{"pose":[{},{},{}],"velocity":[{},{}],"speed_mps":{}}},)"
        R"("goal_index":{},"goal":[{},{},{}],"limits":{},"others":[)",
        s.step, finite(s.t_s), finite(s.pose.x_m), finite(s.pose.y_m), finite(s.pose.yaw_rad),
        finite(s.velocity_mps.x()), finite(s.velocity_mps.y()), finite(s.speed_mps), s.goal_index, g.x_m, g.y_m,
        g.yaw_rad, limits_);
    for (std::size_t k = 0; k < s.others.size(); ++k) {
      const ForeignOther& o = s.others[k];
      fmt::format_to(it, R"({}{{"name":"{}","pose":[{},{},{}],"velocity":[{},{}],"radius_m":{},"is_human":{}}})",
                     k ? "," : "", o.name, finite(o.position_m.x()), finite(o.position_m.y()), finite(o.yaw_rad),
                     finite(o.velocity_mps.x()), finite(o.velocity_mps.y()), o.radius_m, o.is_human);
    }
    out += "]}\n";
    return out;
  }

  void CheckVersion(const json& hello) {
    const auto v = hello.find("version");
    if (hello.value("protocol", "") != kProtocolName || v == hello.end() || !v->is_number_integer())
      Malformed(
          fmt::format("the hello must say protocol '{}' and its integer version; got {}", kProtocolName, hello.dump()));
    if (v->get<long long>() != kProtocolVersion)
      throw std::runtime_error(fmt::format("the planner speaks protocol version {}, hrisim speaks version {}",
                                           v->get<long long>(), kProtocolVersion));
  }

  // The next line as a JSON object of type `want` ("" = any but error), or an error naming it.
  json Receive(const std::string& want, Clock::time_point deadline, const std::string& what) {
    std::string line;
    try {
      line = session_->process->ReadLine(deadline);
    } catch (const ProcessError& e) {
      const std::string text = e.what();
      if (text.rfind("no answer in time", 0) == 0) {
        const double limit = want == "" ? shared_->step_timeout_s : shared_->start_timeout_s;
        throw ProcessError(fmt::format("no answer to {} within {} = {:g} s{}", what,
                                       want == "" ? "step_timeout_s" : "start_timeout_s", limit, text.substr(17)));
      }
      throw ProcessError(fmt::format("while waiting for the answer to {}: {}", what, text));
    }
    return ParseReply(line, want, what);
  }

  // Runs `f`; any failure kills the process (the next trial starts a fresh one) and is rethrown
  // naming the planner and when it happened.
  template <typename F>
  void Guard(F&& f, const std::string& when) {
    try {
      f();
    } catch (const std::exception& e) {
      session_.reset();  // ChildProcess' destructor: stop, kill, reap
      throw std::runtime_error(fmt::format("external planner {} {}: {}", shared_->display, when, e.what()));
    }
  }

  void Release() {
    if (session_) IdleSessions()[shared_->key].push_back(std::move(session_));
  }

  std::shared_ptr<const ExternalShared> shared_;
  std::unique_ptr<Session> session_;
  std::string limits_;  // the step message's limits, as JSON (the same every step)
};

RobotControllerMaker PrepareExternal(const ConfigNode& params, const AgentContext& context) {
  ExternalConfig c;
  ExternalParamTable().Parse(params, &c);
  auto ext = std::make_shared<ExternalShared>();
  const ConfigNode command = params["command"];
  if (command.IsScalar()) {
    ext->command.push_back(command.AsString());
  } else {
    if (!command.IsSequence() || command.size() == 0)
      command.Fail("command must be a non-empty list: [program, arguments...]");
    for (std::size_t k = 0; k < command.size(); ++k) ext->command.push_back(command.At(k).AsString());
  }
  if (ext->command.front().empty()) command.Fail("command: the program is empty");
  if (!(c.step_timeout_s > 0) || !(c.start_timeout_s > 0))
    params.Fail("step_timeout_s and start_timeout_s must be positive");
  fs::path dir;
  std::error_code ec;
  if (params.file && fs::is_regular_file(*params.file, ec))
    dir = fs::absolute(fs::path(*params.file), ec).parent_path();
  if (!c.working_directory.empty()) dir = dir / c.working_directory;
  if (const std::string why = dir.empty() ? "" : PathKindProblem(dir.string(), PathKind::kDirectory); !why.empty())
    params.Fail(fs::exists(dir, ec) ? fmt::format("working directory {}: {}", dir.string(), why)
                                    : fmt::format("working directory {} does not exist", dir.string()));
  ext->working_directory = dir.string();
  for (const std::string& a : ext->command) ext->display += (ext->display.empty() ? "[" : ", ") + a;
  ext->display += "]";
  const json config = json::parse(ConfigJson(params));
  const json hello = {
      {"type", "hello"}, {"protocol", kProtocolName}, {"version", kProtocolVersion}, {"config", config}};
  ext->hello = hello.dump() + "\n";
  for (const std::string& a : ext->command) ext->key += a + '\0';
  ext->key += ext->working_directory + '\0' + ext->hello;
  ext->step_timeout_s = c.step_timeout_s;
  ext->start_timeout_s = c.start_timeout_s;
  std::shared_ptr<const ForeignShared> shared = PrepareForeignShared(params, context, c.foreign, "external");
  return [shared, ext] { return std::make_unique<ForeignController>(shared, std::make_unique<ExternalPlanner>(ext)); };
}

}  // namespace

ForeignReply ParseStepReplyLine(const std::string& line) { return StepReply(ParseReply(line, "", "a step")); }

Registry<RobotControllerFactory>::Entry ExternalControllerEntry() {
  return {"external", "a planner in another process, in JSON lines over stdin/stdout (docs/external-planners.md)",
          ExternalParamTable().Describe(), PrepareExternal};
}

}  // namespace hrisim
