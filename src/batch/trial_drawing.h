// What renders draw for a trial (docs/renders.md): each agent drawn as a person or a B21 in its
// palette colour (render/palette.h), its trajectory so far in that colour, each robot's current
// plan dashed, and the thesis' figure styles. Shared by `render`, `run --render` and the Python
// module's `render()`.
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"
#include "sim/trial.h"

namespace hrisim {

// frame: figures, trails and plans; footprints: bounding circles at regular intervals, earlier
// ones dashed (Fig 3.11, 3.14); plan: trails with positions at regular intervals and the current
// plans (Fig 3.17a).
enum class RenderStyle { kFrame, kFootprints, kPlan };

// "frame" | "footprints" | "plan"; returns false (and leaves *out untouched) otherwise.
bool ParseRenderStyle(const std::string& name, RenderStyle* out);

struct TrialDrawing {
  RenderStyle style = RenderStyle::kFrame;
  double interval_s = 2.0;  // footprints and position marks: one every interval_s
  bool scale_bar = false;
  bool legend = false;
  bool time_stamp = false;
};

// The agents (names, colours by the palette's rule, footprints) and items of `scenario`.
SceneLook TrialSceneLook(const Scenario& scenario, Background background = Background::kFloor, bool crop = false,
                         int multisamples = 0);

// One frame of `result` at `d`'s time; `others`: further trials of the same configuration whose
// trails are drawn faintly underneath (Fig 3.17b).
FrameOverlays TrialFrame(const Scenario& scenario, const TrialResult& result, const mjData* d,
                         const TrialDrawing& drawing = {}, const std::vector<TrialResult>& others = {});

}  // namespace hrisim
