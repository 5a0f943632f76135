// MuJoCo's process-global error and warning hooks. The default error handler prints, waits
// on getchar() and exits; ours throws, so a bad model or a diverging trial becomes an error
// the caller can report. Warnings are counted in mjData::warning and checked after each trial.
#pragma once

#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

namespace hrisim {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Idempotent and thread-safe; call before any MuJoCo use.
void InstallMujocoHandlers();

// Text of the warnings recorded in d (empty when there are none).
std::string DescribeWarnings(const mjData* d);

}  // namespace hrisim
