#include "recordings/recording.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <string_view>

#include <fmt/core.h>

#include "common/config_error.h"
#include "common/io.h"

namespace hrisim {
namespace {

namespace fs = std::filesystem;

// The lines of a text file, numbered from 1, without their line ends (\n or \r\n).
std::vector<std::string_view> Lines(const std::string& text) {
  std::vector<std::string_view> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    begin = end + 1;
  }
  return lines;
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Whitespace-separated fields of one line.
std::vector<std::string_view> Fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !IsSpace(line[i])) ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

// A finite number in the whole field, or throws "FILE:LINE: expected WHAT, got 'FIELD'".
double Number(std::string_view field, const std::string& file, std::size_t line, const std::string& what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(v))
    throw ConfigError(fmt::format("{}:{}: expected {} (a number), got '{}'", file, line, what, field));
  return v;
}

// A number with an integer value (obsmat writes frames and ids as 7.8000000e+02).
int Integer(std::string_view field, const std::string& file, std::size_t line, const std::string& what) {
  const double v = Number(field, file, line, what);
  if (v != std::floor(v) || std::fabs(v) > 1e9)
    throw ConfigError(fmt::format("{}:{}: expected {} (an integer), got '{}'", file, line, what, field));
  return static_cast<int>(v);
}

struct RawSample {
  int frame;
  Vec2 pos_m, vel_mps;
};

int MostCommonFrameStep(const std::map<int, std::vector<RawSample>>& tracks) {
  std::map<int, int> counts;
  for (const auto& [id, samples] : tracks)
    for (std::size_t k = 1; k < samples.size(); ++k) ++counts[samples[k].frame - samples[k - 1].frame];
  int best = 0, best_count = 0;
  for (const auto& [step, count] : counts)
    if (count > best_count) best = step, best_count = count;
  return best;
}

std::vector<std::vector<int>> ReadGroups(const std::string& path, const std::map<int, std::vector<RawSample>>& known) {
  std::vector<std::vector<int>> lines;
  const std::string text = ReadFile(path, "groups file");
  const std::vector<std::string_view> rows = Lines(text);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<int> ids;
    for (std::string_view f : Fields(rows[i])) {
      const int id = Integer(f, path, i + 1, "a person id");
      if (!known.count(id))
        throw ConfigError(fmt::format("{}:{}: person {} has no track in obsmat.txt", path, i + 1, id));
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
    if (!ids.empty()) lines.push_back(std::move(ids));
  }
  // Lines that share a person are one group (ETH lists 238 on two lines and 319-324 as two
  // overlapping lines): union-find over the lines.
  std::vector<std::size_t> parent(lines.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::map<int, std::size_t> line_of;
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (int id : lines[l]) {
      auto [it, fresh] = line_of.emplace(id, l);
      if (!fresh) parent[root(l)] = root(it->second);
    }
  std::map<std::size_t, std::vector<int>> merged;  // by the root line, so the file's order is kept
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (int id : lines[l]) {
      std::vector<int>& g = merged[root(l)];
      if (std::find(g.begin(), g.end(), id) == g.end()) g.push_back(id);
    }
  std::vector<std::vector<int>> groups;
  for (auto& [l, ids] : merged)
    if (ids.size() >= 2) groups.push_back(std::move(ids));
  return groups;
}

std::vector<Vec2> ReadDestinations(const std::string& path) {
  std::vector<Vec2> out;
  const std::string text = ReadFile(path, "destinations file");
  const std::vector<std::string_view> rows = Lines(text);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<std::string_view> f = Fields(rows[i]);
    if (f.empty()) continue;
    if (f.size() != 2)
      throw ConfigError(fmt::format("{}:{}: expected 2 numbers (x y), got {} fields", path, i + 1, f.size()));
    out.emplace_back(Number(f[0], path, i + 1, "x"), Number(f[1], path, i + 1, "y"));
  }
  return out;
}

// The value of attribute `name` in one XML tag's text, e.g. x1="-0.793".
double Attribute(std::string_view tag, const std::string& name, const std::string& file, std::size_t line) {
  std::size_t at = 0;
  while ((at = tag.find(name, at)) != std::string_view::npos) {
    const bool starts = at > 0 && IsSpace(tag[at - 1]);
    std::size_t i = at + name.size();
    while (i < tag.size() && IsSpace(tag[i])) ++i;
    if (starts && i < tag.size() && tag[i] == '=') {
      ++i;
      while (i < tag.size() && IsSpace(tag[i])) ++i;
      if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) break;
      const char quote = tag[i];
      const std::size_t end = tag.find(quote, i + 1);
      if (end == std::string_view::npos) break;
      return Number(tag.substr(i + 1, end - i - 1), file, line, "attribute " + name);
    }
    at += name.size();
  }
  std::string one_line;  // the tag as one line, its whitespace runs as single spaces
  for (char c : tag)
    if (!IsSpace(c) && c != '\n')
      one_line += c;
    else if (!one_line.empty() && one_line.back() != ' ')
      one_line += ' ';
  throw ConfigError(fmt::format("{}:{}: expected attribute {}=\"NUMBER\" in {}", file, line, name, one_line));
}

// map.xml (OpenTraj's Trial format): every <Line x1 y1 x2 y2/> and <Circle x y radius/>; other
// elements are ignored. A tag runs to its '>' and may span lines; its line is where it starts.
void ReadMap(const std::string& path, Recording* rec) {
  const std::string text = ReadFile(path, "map file");
  std::size_t line = 1, pos = 0;
  while (true) {
    const std::size_t open = text.find('<', pos);
    if (open == std::string::npos) break;
    line += std::count(text.begin() + pos, text.begin() + open, '\n');
    const std::size_t close = text.find('>', open);
    if (close == std::string::npos) throw ConfigError(fmt::format("{}:{}: expected '>' closing the tag", path, line));
    const std::string_view tag(text.data() + open, close - open + 1);
    std::size_t name_end = 1;
    while (name_end < tag.size() && !IsSpace(tag[name_end]) && tag[name_end] != '/' && tag[name_end] != '>') ++name_end;
    const std::string_view name = tag.substr(1, name_end - 1);
    if (name == "Line") {
      rec->obstacles.push_back({{Attribute(tag, "x1", path, line), Attribute(tag, "y1", path, line)},
                                {Attribute(tag, "x2", path, line), Attribute(tag, "y2", path, line)}});
    } else if (name == "Circle") {
      const double r = Attribute(tag, "radius", path, line);
      if (!(r > 0)) throw ConfigError(fmt::format("{}:{}: expected a positive radius, got {}", path, line, r));
      rec->pillars.push_back({{Attribute(tag, "x", path, line), Attribute(tag, "y", path, line)}, r});
    }
    line += std::count(text.begin() + open, text.begin() + close, '\n');
    pos = close + 1;
  }
}

}  // namespace

int KnownFramesPerSample(const std::string& scene) {
  if (scene == "eth") return 6;
  if (scene == "hotel" || scene == "zara01") return 10;
  return 0;
}

const Track* Recording::Find(int id) const {
  auto it = std::lower_bound(tracks.begin(), tracks.end(), id, [](const Track& t, int v) { return t.id < v; });
  return it != tracks.end() && it->id == id ? &*it : nullptr;
}

double Recording::start_s() const {
  double t = tracks.empty() ? 0.0 : tracks.front().start_s();
  for (const Track& tr : tracks) t = std::min(t, tr.start_s());
  return t;
}

double Recording::end_s() const {
  double t = tracks.empty() ? 0.0 : tracks.front().end_s();
  for (const Track& tr : tracks) t = std::max(t, tr.end_s());
  return t;
}

Recording LoadRecording(const std::string& dir, const RecordingOptions& options) {
  if (!(options.sample_period_s > 0))
    throw ConfigError(fmt::format("sample period must be positive, got {}", options.sample_period_s));
  Recording rec;
  rec.name = fs::path(dir).lexically_normal().filename().string();
  if (rec.name.empty() || rec.name == ".")
    rec.name = fs::path(dir).lexically_normal().parent_path().filename().string();
  rec.sample_period_s = options.sample_period_s;

  const std::string obsmat = (fs::path(dir) / "obsmat.txt").string();
  const std::string text = ReadFile(obsmat, "recording (obsmat.txt)");
  std::map<int, std::vector<RawSample>> raw;
  std::map<std::pair<int, int>, std::size_t> seen;  // (id, frame) → line
  const std::vector<std::string_view> rows = Lines(text);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<std::string_view> f = Fields(rows[i]);
    if (f.empty()) continue;
    if (f.size() != 8)
      throw ConfigError(fmt::format("{}:{}: expected 8 numbers (frame id pos_x pos_z pos_y v_x v_z v_y), got {} fields",
                                    obsmat, i + 1, f.size()));
    const int frame = Integer(f[0], obsmat, i + 1, "a frame number");
    const int id = Integer(f[1], obsmat, i + 1, "a person id");
    auto [it, fresh] = seen.emplace(std::make_pair(id, frame), i + 1);
    if (!fresh)
      throw ConfigError(
          fmt::format("{}:{}: person {} at frame {} again (first at line {})", obsmat, i + 1, id, frame, it->second));
    raw[id].push_back({frame,
                       {Number(f[2], obsmat, i + 1, "pos_x"), Number(f[4], obsmat, i + 1, "pos_y")},
                       {Number(f[5], obsmat, i + 1, "v_x"), Number(f[7], obsmat, i + 1, "v_y")}});
  }
  if (raw.empty()) throw ConfigError(fmt::format("{}: expected at least one annotated person, got none", obsmat));
  int first_frame = raw.begin()->second.front().frame;
  for (auto& [id, samples] : raw) {
    std::sort(samples.begin(), samples.end(), [](const RawSample& a, const RawSample& b) { return a.frame < b.frame; });
    first_frame = std::min(first_frame, samples.front().frame);
  }
  const int data_step = MostCommonFrameStep(raw);
  const int known_step = KnownFramesPerSample(rec.name);
  if (options.frames_per_sample > 0) {
    rec.frames_per_sample = options.frames_per_sample;
  } else if (known_step > 0) {
    if (data_step > 0 && data_step != known_step)
      throw ConfigError(fmt::format("{}: scene '{}' steps its frame numbers by {} per annotation, but the data by {}",
                                    obsmat, rec.name, known_step, data_step));
    rec.frames_per_sample = known_step;
  } else {
    if (data_step <= 0)
      throw ConfigError(fmt::format("{}: cannot derive the frame step (no person has two samples); give it", obsmat));
    rec.frames_per_sample = data_step;
  }
  rec.first_frame = first_frame;
  const double s_per_frame = rec.sample_period_s / rec.frames_per_sample;
  for (const auto& [id, samples] : raw) {
    Track t;
    t.id = id;
    for (const RawSample& r : samples) t.samples.push_back({(r.frame - first_frame) * s_per_frame, r.pos_m, r.vel_mps});
    rec.tracks.push_back(std::move(t));
  }

  const fs::path groups = fs::path(dir) / "groups.txt";
  if (fs::exists(groups)) rec.groups = ReadGroups(groups.string(), raw);
  for (std::size_t g = 0; g < rec.groups.size(); ++g)
    for (int id : rec.groups[g]) {
      auto it =
          std::lower_bound(rec.tracks.begin(), rec.tracks.end(), id, [](const Track& t, int v) { return t.id < v; });
      it->group = static_cast<int>(g);
    }
  const fs::path destinations = fs::path(dir) / "destinations.txt";
  if (fs::exists(destinations)) rec.destinations = ReadDestinations(destinations.string());
  const fs::path map = fs::path(dir) / "map.xml";
  if (fs::exists(map)) ReadMap(map.string(), &rec);
  return rec;
}

namespace {

// The heading of the nearest sample (backwards first) from index k where the person walked.
double WalkingHeading(const Track& track, std::size_t k) {
  for (std::size_t i = k + 1; i-- > 0;)
    if (track.samples[i].vel_mps.norm() >= kStandingSpeed_mps)
      return std::atan2(track.samples[i].vel_mps.y(), track.samples[i].vel_mps.x());
  for (std::size_t i = k + 1; i < track.samples.size(); ++i)
    if (track.samples[i].vel_mps.norm() >= kStandingSpeed_mps)
      return std::atan2(track.samples[i].vel_mps.y(), track.samples[i].vel_mps.x());
  return 0.0;
}

double HeadingOf(const Track& track, std::size_t k, const Vec2& vel_mps) {
  if (vel_mps.norm() >= kStandingSpeed_mps) return std::atan2(vel_mps.y(), vel_mps.x());
  return WalkingHeading(track, k);
}

}  // namespace

TrackState TrackAt(const Track& track, double t_s, Interpolation interpolation) {
  TrackState s;
  const std::vector<TrackSample>& q = track.samples;
  if (q.empty()) return s;
  if (t_s < q.front().t_s || t_s > q.back().t_s) {
    const bool before = t_s < q.front().t_s;
    s.pos_m = before ? q.front().pos_m : q.back().pos_m;
    s.heading_rad = HeadingOf(track, before ? 0 : q.size() - 1, before ? q.front().vel_mps : q.back().vel_mps);
    return s;
  }
  s.present = true;
  // The interval [k, k+1] holding t (the last sample: k = size − 1).
  auto it = std::upper_bound(q.begin(), q.end(), t_s, [](double t, const TrackSample& a) { return t < a.t_s; });
  const std::size_t k = static_cast<std::size_t>(it - q.begin()) - 1;
  if (k + 1 >= q.size() || t_s == q[k].t_s) {
    s.pos_m = q[k].pos_m;
    s.vel_mps = q[k].vel_mps;
    if (interpolation == Interpolation::kLinear && q.size() > 1) {
      const std::size_t a = k + 1 < q.size() ? k : k - 1;
      s.vel_mps = (q[a + 1].pos_m - q[a].pos_m) / (q[a + 1].t_s - q[a].t_s);
    }
    s.heading_rad = HeadingOf(track, k, s.vel_mps);
    return s;
  }
  const TrackSample& a = q[k];
  const TrackSample& b = q[k + 1];
  const double h = b.t_s - a.t_s;
  const double u = (t_s - a.t_s) / h;
  if (interpolation == Interpolation::kLinear) {
    s.pos_m = a.pos_m + u * (b.pos_m - a.pos_m);
    s.vel_mps = (b.pos_m - a.pos_m) / h;
  } else {
    // Cubic Hermite basis on [0, 1] and its derivative (divided by h for d/dt).
    const double u2 = u * u, u3 = u2 * u;
    s.pos_m = (2 * u3 - 3 * u2 + 1) * a.pos_m + (u3 - 2 * u2 + u) * h * a.vel_mps + (-2 * u3 + 3 * u2) * b.pos_m +
              (u3 - u2) * h * b.vel_mps;
    s.vel_mps = ((6 * u2 - 6 * u) * a.pos_m + (3 * u2 - 4 * u + 1) * h * a.vel_mps + (-6 * u2 + 6 * u) * b.pos_m +
                 (3 * u2 - 2 * u) * h * b.vel_mps) /
                h;
  }
  s.heading_rad = HeadingOf(track, k, s.vel_mps);
  return s;
}

Recording SelectWindow(const Recording& recording, double t0_s, double t1_s) {
  if (!(t1_s >= t0_s))
    throw ConfigError(fmt::format("time window [{}, {}] s: the end is before the start", t0_s, t1_s));
  constexpr double kEps_s = 1e-9;  // sample times are products of frame numbers
  Recording out = recording;
  out.tracks.clear();
  out.groups.clear();
  for (const Track& t : recording.tracks) {
    Track kept = t;
    kept.group = -1;
    kept.samples.clear();
    for (const TrackSample& s : t.samples)
      if (s.t_s >= t0_s - kEps_s && s.t_s <= t1_s + kEps_s) kept.samples.push_back(s);
    if (!kept.samples.empty()) out.tracks.push_back(std::move(kept));
  }
  for (const std::vector<int>& g : recording.groups) {
    std::vector<int> kept;
    for (int id : g)
      if (out.Find(id)) kept.push_back(id);
    if (kept.size() < 2) continue;
    for (Track& t : out.tracks)
      if (std::find(kept.begin(), kept.end(), t.id) != kept.end()) t.group = static_cast<int>(out.groups.size());
    out.groups.push_back(std::move(kept));
  }
  return out;
}

double PathLength(const Track& track) {
  double length = 0.0;
  for (std::size_t k = 1; k < track.samples.size(); ++k)
    length += (track.samples[k].pos_m - track.samples[k - 1].pos_m).norm();
  return length;
}

}  // namespace hrisim
