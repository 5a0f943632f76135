#include "tasks/task_metrics.h"

#include <algorithm>

namespace hrisim {

std::string FormatLocationSequence(const std::vector<std::string>& locations) {
  std::string out;
  const std::string* last = nullptr;
  for (const std::string& l : locations) {
    if (last && *last == l) continue;
    out += (out.empty() ? "" : "-") + l;
    last = &l;
  }
  return out;
}

int ClassifySequence(const std::string& sequence, const std::vector<std::string>& classes) {
  const auto it = std::find(classes.begin(), classes.end(), sequence);
  return it == classes.end() ? -1 : static_cast<int>(it - classes.begin());
}

void TaskLog::ActionDone(const TaskAction& action, double /*t_s*/) {
  locations_.push_back(action.location);
  ++(action.kind == ActionKind::kPick ? picks_ : places_);
}

void TaskLog::GoalDone(int goal_index, double t_s) {
  if (goal_index >= 0 && goal_index < static_cast<int>(goal_done_s_.size())) goal_done_s_[goal_index] = t_s;
}

void TaskLog::Moved(Vec2 position_m) {
  if (have_last_ && std::isnan(done_s_)) distance_m_ += (position_m - last_m_).norm();
  last_m_ = position_m;
  have_last_ = true;
}

void TaskLog::Waited(double dt_s, double distance_m) {
  wait_s_ += dt_s;
  wait_distance_s_m_ += dt_s * distance_m;
  wait_max_m_ = std::max(wait_max_m_, distance_m);
}

double TaskLog::wait_mean_distance_m() const { return wait_s_ > 0 ? wait_distance_s_m_ / wait_s_ : kNaN; }

}  // namespace hrisim
