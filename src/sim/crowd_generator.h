// The `crowds` key of a scenario (docs/scenario-format.md#crowds, docs/crowds.md#large-crowds):
// a count of people, the area they start in and the flow they walk (one goal area or point per
// leg), written out as that many `agents` entries before the scenario is read, so 10,000 people
// take a few lines instead of a block each. Starts and goals are drawn from the crowd's own
// generator (its seed, or the scenario's, mixed with the crowd's name): the same file gives the
// same people on every machine and for every trial; each trial's randomness stays in the
// behaviours (jitter, waits, speeds).
#pragma once

#include <cstdint>

#include "common/config.h"

namespace hrisim {

// The root with `crowds` removed and its people appended to `agents` (created when absent);
// the root itself when it has no `crowds`. The people's behaviour values are the crowd's own
// nodes, so an error in one names the crowd's line.
ConfigNode ExpandCrowds(const ConfigNode& root, uint64_t scenario_seed);

}  // namespace hrisim
