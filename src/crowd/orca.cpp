#include "crowd/orca.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

OrcaObstacles::OrcaObstacles(const std::vector<std::vector<Vec2>>& polygons) {
  for (const std::vector<Vec2>& poly : polygons) {
    const int n = static_cast<int>(poly.size());
    if (n < 2) continue;
    const int first = static_cast<int>(vertices_.size());
    for (int k = 0; k < n; ++k) {
      Vertex v;
      v.point_m = poly[k];
      v.next = first + (k + 1) % n;
      v.previous = first + (k + n - 1) % n;
      v.direction = (poly[(k + 1) % n] - poly[k]).normalized();
      // A two-vertex wall has two faces, both convex ends; otherwise convex when the next
      // vertex turns left (counter-clockwise polygon).
      v.convex = n == 2 || Det(poly[k] - poly[(k + n - 1) % n], poly[(k + 1) % n] - poly[k]) >= 0;
      vertices_.push_back(v);
    }
  }
}

void OrcaObstacles::Near(Vec2 p, double range_m, std::vector<std::pair<double, int>>* out) const {
  out->clear();
  const double range2 = range_m * range_m;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Vertex& a = vertices_[i];
    const Vertex& b = vertices_[a.next];
    // The free side is on the right of a → b.
    if (Det(b.point_m - a.point_m, p - a.point_m) >= 0) continue;
    const Vec2 q =
        a.point_m +
        std::clamp((p - a.point_m).dot(b.point_m - a.point_m) / (b.point_m - a.point_m).squaredNorm(), 0.0, 1.0) *
            (b.point_m - a.point_m);
    const double d2 = (p - q).squaredNorm();
    if (d2 < range2) out->emplace_back(d2, static_cast<int>(i));
  }
  std::sort(out->begin(), out->end());
}

void AppendOrcaObstacleLines(const OrcaObstacles& obstacles, const std::vector<std::pair<double, int>>& near, Vec2 p,
                             Vec2 v, double r, double tau, std::vector<OrcaLine>* lines) {
  const std::vector<OrcaObstacles::Vertex>& vs = obstacles.vertices();
  const double inv_tau = 1.0 / tau;
  const double r2 = r * r;
  const std::size_t begin = lines->size();
  auto left_tangent = [&](Vec2 rel, double leg) -> Vec2 {  // the left leg's direction from vertex rel
    return Vec2(rel.x() * leg - rel.y() * r, rel.x() * r + rel.y() * leg) / rel.squaredNorm();
  };
  auto right_tangent = [&](Vec2 rel, double leg) -> Vec2 {
    return Vec2(rel.x() * leg + rel.y() * r, -rel.x() * r + rel.y() * leg) / rel.squaredNorm();
  };
  auto push = [&](Vec2 point, Vec2 direction) { lines->push_back({point, direction}); };
  for (const auto& [d2, index] : near) {
    const OrcaObstacles::Vertex* o1 = &vs[index];
    const OrcaObstacles::Vertex* o2 = &vs[o1->next];
    const Vec2 rel1 = o1->point_m - p, rel2 = o2->point_m - p;
    // Skip an edge whose truncated obstacle the lines so far already exclude.
    bool covered = false;
    for (std::size_t j = begin; j < lines->size() && !covered; ++j) {
      const OrcaLine& l = (*lines)[j];
      covered = Det(inv_tau * rel1 - l.point, l.direction) - inv_tau * r >= -kEps &&
                Det(inv_tau * rel2 - l.point, l.direction) - inv_tau * r >= -kEps;
    }
    if (covered) continue;
    const double dist1 = rel1.squaredNorm(), dist2 = rel2.squaredNorm();
    const Vec2 edge = o2->point_m - o1->point_m;
    const double s = (-rel1).dot(edge) / edge.squaredNorm();
    const double dist_line = (-rel1 - s * edge).squaredNorm();
    // Already touching: forbid every velocity towards the obstacle (the line through 0).
    if (s < 0 && dist1 <= r2) {
      if (o1->convex) push(Vec2::Zero(), Vec2(-rel1.y(), rel1.x()).normalized());
      continue;
    }
    if (s > 1 && dist2 <= r2) {
      if (o2->convex && Det(rel2, o2->direction) >= 0) push(Vec2::Zero(), Vec2(-rel2.y(), rel2.x()).normalized());
      continue;
    }
    if (s >= 0 && s <= 1 && dist_line <= r2) {
      push(Vec2::Zero(), -o1->direction);
      continue;
    }
    // The legs of the truncated obstacle; seen obliquely, both come from one vertex.
    Vec2 left_leg, right_leg;
    if (s < 0 && dist_line <= r2) {
      if (!o1->convex) continue;
      o2 = o1;
      const double leg = std::sqrt(dist1 - r2);
      left_leg = left_tangent(rel1, leg);
      right_leg = right_tangent(rel1, leg);
    } else if (s > 1 && dist_line <= r2) {
      if (!o2->convex) continue;
      o1 = o2;
      const double leg = std::sqrt(dist2 - r2);
      left_leg = left_tangent(rel2, leg);
      right_leg = right_tangent(rel2, leg);
    } else {
      left_leg = o1->convex ? left_tangent(rel1, std::sqrt(dist1 - r2)) : Vec2(-o1->direction);
      right_leg = o2->convex ? right_tangent(rel2, std::sqrt(dist2 - r2)) : o1->direction;
    }
    // At a convex vertex a leg pointing into the neighbouring edge is replaced by that edge;
    // a velocity closest to such a "foreign" leg is constrained by the neighbour instead.
    bool left_foreign = false, right_foreign = false;
    const OrcaObstacles::Vertex& left_neighbour = vs[o1->previous];
    if (o1->convex && Det(left_leg, -left_neighbour.direction) >= 0) {
      left_leg = -left_neighbour.direction;
      left_foreign = true;
    }
    if (o2->convex && Det(right_leg, o2->direction) <= 0) {
      right_leg = o2->direction;
      right_foreign = true;
    }
    const Vec2 left_cutoff = inv_tau * (o1->point_m - p), right_cutoff = inv_tau * (o2->point_m - p);
    const Vec2 cutoff = right_cutoff - left_cutoff;
    const bool one_vertex = o1 == o2;
    const double t = one_vertex ? 0.5 : (v - left_cutoff).dot(cutoff) / cutoff.squaredNorm();
    const double t_left = (v - left_cutoff).dot(left_leg), t_right = (v - right_cutoff).dot(right_leg);
    auto on_circle = [&](Vec2 centre) {
      const Vec2 w = (v - centre).normalized();
      push(centre + r * inv_tau * w, Vec2(w.y(), -w.x()));
    };
    if ((t < 0 && t_left < 0) || (one_vertex && t_left < 0 && t_right < 0)) {
      on_circle(left_cutoff);
      continue;
    }
    if (t > 1 && t_right < 0) {
      on_circle(right_cutoff);
      continue;
    }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double d_cut = (t < 0 || t > 1 || one_vertex) ? kInf : (v - (left_cutoff + t * cutoff)).squaredNorm();
    const double d_left = t_left < 0 ? kInf : (v - (left_cutoff + t_left * left_leg)).squaredNorm();
    const double d_right = t_right < 0 ? kInf : (v - (right_cutoff + t_right * right_leg)).squaredNorm();
    auto along = [&](Vec2 at, Vec2 direction) {
      push(at + r * inv_tau * Vec2(-direction.y(), direction.x()), direction);
    };
    if (d_cut <= d_left && d_cut <= d_right) {
      along(left_cutoff, -o1->direction);
    } else if (d_left <= d_right) {
      if (!left_foreign) along(left_cutoff, left_leg);
    } else if (!right_foreign) {
      along(right_cutoff, -right_leg);
    }
  }
}

Vec2 SolveOrca(const std::vector<OrcaLine>& lines, int num_hard, double max_speed, Vec2 preferred) {
  Vec2 v = Vec2::Zero();
  const std::size_t failed = Program2(lines, max_speed, preferred, false, &v);
  if (failed < lines.size()) Program3(lines, num_hard, failed, max_speed, &v);
  return v;
}

}  // namespace hrisim
