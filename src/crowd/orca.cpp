#include "crowd/orca.h"

#include <algorithm>
#include <cmath>

namespace hrisim {

namespace {

constexpr double kEps = 1e-9;

double Det(Vec2 a, Vec2 b) { return a.x() * b.y() - a.y() * b.x(); }

// The optimum on line `k` subject to lines [0, k) and the speed disc (§5.2's 1-D program).
bool OnLine(const std::vector<OrcaLine>& lines, std::size_t k, double radius, Vec2 opt, bool direction_opt, Vec2* out) {
  const OrcaLine& l = lines[k];
  const double dot = l.point.dot(l.direction);
  const double disc = dot * dot + radius * radius - l.point.squaredNorm();
  if (disc < 0) return false;  // the line misses the speed disc
  const double root = std::sqrt(disc);
  double t_left = -dot - root, t_right = -dot + root;
  for (std::size_t i = 0; i < k; ++i) {
    const double denom = Det(l.direction, lines[i].direction);
    const double numer = Det(lines[i].direction, l.point - lines[i].point);
    if (std::abs(denom) <= kEps) {
      if (numer < 0) return false;  // parallel and on the forbidden side
      continue;
    }
    const double t = numer / denom;
    if (denom >= 0)
      t_right = std::min(t_right, t);
    else
      t_left = std::max(t_left, t);
    if (t_left > t_right) return false;
  }
  if (direction_opt) {
    *out = l.point + (opt.dot(l.direction) > 0 ? t_right : t_left) * l.direction;
  } else {
    const double t = std::clamp(l.direction.dot(opt - l.point), t_left, t_right);
    *out = l.point + t * l.direction;
  }
  return true;
}

// The 2-D program: returns the index of the first line that made it infeasible, or lines.size().
std::size_t Program2(const std::vector<OrcaLine>& lines, double radius, Vec2 opt, bool direction_opt, Vec2* out) {
  if (direction_opt)
    *out = opt * radius;  // opt is a unit direction
  else if (opt.squaredNorm() > radius * radius)
    *out = opt.normalized() * radius;
  else
    *out = opt;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (Det(lines[i].direction, lines[i].point - *out) <= 0) continue;  // already satisfied
    const Vec2 keep = *out;
    if (!OnLine(lines, i, radius, opt, direction_opt, out)) {
      *out = keep;
      return i;
    }
  }
  return lines.size();
}

// Infeasible: minimise the largest violation of the soft lines, keeping the hard ones (§5.3).
void Program3(const std::vector<OrcaLine>& lines, int num_hard, std::size_t begin, double radius, Vec2* out) {
  double distance = 0;
  std::vector<OrcaLine> projected;
  for (std::size_t i = begin; i < lines.size(); ++i) {
    if (Det(lines[i].direction, lines[i].point - *out) <= distance) continue;
    projected.assign(lines.begin(), lines.begin() + num_hard);
    for (std::size_t j = num_hard; j < i; ++j) {
      OrcaLine l;
      const double det = Det(lines[i].direction, lines[j].direction);
      if (std::abs(det) <= kEps) {
        if (lines[i].direction.dot(lines[j].direction) > 0) continue;  // same direction
        l.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        l.point =
            lines[i].point + (Det(lines[j].direction, lines[i].point - lines[j].point) / det) * lines[i].direction;
      }
      const Vec2 d = lines[j].direction - lines[i].direction;
      if (d.squaredNorm() < kEps * kEps) continue;
      l.direction = d.normalized();
      projected.push_back(l);
    }
    const Vec2 keep = *out;
    if (Program2(projected, radius, Vec2(-lines[i].direction.y(), lines[i].direction.x()), true, out) <
        projected.size())
      *out = keep;  // numerically infeasible: keep the best so far
    distance = Det(lines[i].direction, lines[i].point - *out);
  }
}

}  // namespace

OrcaLine OrcaAgentLine(Vec2 my_v, Vec2 p, Vec2 v_rel, double R, double tau, double step_s, double responsibility) {
  OrcaLine line;
  const double dist2 = p.squaredNorm();
  const double r2 = R * R;
  Vec2 u;
  if (dist2 > r2) {
    // Truncated velocity obstacle: the cone of apex 0 tangent to the disc at p/τ of radius R/τ.
    const Vec2 w = v_rel - p / tau;  // from the cut-off centre to the relative velocity
    const double w2 = w.squaredNorm();
    const double dot = w.dot(p);
    if (dot < 0 && dot * dot > r2 * w2) {
      // Closest boundary point on the cut-off circle.
      const double wl = std::sqrt(w2);
      const Vec2 uw = w / wl;
      line.direction = Vec2(uw.y(), -uw.x());
      u = (R / tau - wl) * uw;
    } else {
      // On a leg of the cone.
      const double leg = std::sqrt(dist2 - r2);
      if (Det(p, w) > 0)
        line.direction = Vec2(p.x() * leg - p.y() * R, p.x() * R + p.y() * leg) / dist2;
      else
        line.direction = -Vec2(p.x() * leg + p.y() * R, -p.x() * R + p.y() * leg) / dist2;
      u = v_rel.dot(line.direction) * line.direction - v_rel;
    }
  } else {
    // Already overlapping: resolve within one step.
    const Vec2 w = v_rel - p / step_s;
    const double wl = w.norm();
    const Vec2 uw = wl > kEps ? Vec2(w / wl) : Vec2(-p.normalized());
    line.direction = Vec2(uw.y(), -uw.x());
    u = (R / step_s - wl) * uw;
  }
  line.point = my_v + responsibility * u;
  return line;
}

Vec2 SolveOrca(const std::vector<OrcaLine>& lines, int num_hard, double max_speed, Vec2 preferred) {
  Vec2 v = Vec2::Zero();
  const std::size_t failed = Program2(lines, max_speed, preferred, false, &v);
  if (failed < lines.size()) Program3(lines, num_hard, failed, max_speed, &v);
  return v;
}

}  // namespace hrisim
