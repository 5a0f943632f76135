#include "world/mujoco_errors.h"

#include <mutex>

#include <fmt/core.h>

#include "world/contact_filter.h"

namespace hrisim {
namespace {

void ThrowOnError(const char* msg) { throw MujocoError(fmt::format("MuJoCo error: {}", msg)); }

// Warnings are read from mjData::warning after each trial; printing them from every worker
// thread would interleave, so the hook stays silent.
void IgnoreWarning(const char*) {}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowOnError;
    mju_user_warning = IgnoreWarning;
    // A stateless midphase (world/contact_filter.h): the same contacts, fewer narrow-phase calls.
    // Left alone when the host program installed a filter of its own.
    if (!mjcb_contactfilter) mjcb_contactfilter = BoxMidphaseFilter;
  });
}

std::string DescribeWarnings(const mjData* d) {
  // Order of mjtWarning in MuJoCo 2.2.2's mjdata.h.
  static const char* kNames[mjNWARNING] = {"near-singular inertia",
                                           "contact buffer full",
                                           "constraint buffer full",
                                           "visual geom buffer full",
                                           "bad qpos",
                                           "bad qvel",
                                           "bad qacc",
                                           "bad ctrl"};
  std::string out;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number == 0) continue;
    out += fmt::format("{}{} (x{}, info {})", out.empty() ? "" : "; ", kNames[i], d->warning[i].number,
                       d->warning[i].lastinfo);
  }
  return out;
}

}  // namespace hrisim
