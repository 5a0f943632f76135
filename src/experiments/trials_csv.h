// trials.csv: one row per trial, stable column names (documented in the README).
#pragma once

#include <string>
#include <vector>

#include "experiments/trial.h"

namespace hrisim {

struct TrialRow {
  std::string trial_id;
  std::string variant = "default";
  TrialResult result;
};

// Header and rows as CSV text; per-agent columns are "<agent>.<metric>".
std::string FormatTrialsCsv(const std::vector<std::string>& agent_names, const std::vector<TrialRow>& rows);

}  // namespace hrisim
