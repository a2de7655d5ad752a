// The `render:` key of a scenario (docs/scenarios.md, docs/rendering.md): frame rate, size,
// camera, trace site, shadows, phase panels and the joints that get one, layout. Strict like
// the rest of the loader: unknown keys and bad values fail with file:line:col; camera, site,
// panel joints and compare variants are checked against the model and the file now, not when
// the frames are drawn.
#pragma once

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

constexpr int kMaxRenderSide = 8192;  // pixels; beyond this a size is a typo (and 200 MB a frame)

// Fills s.render when `render:` is present in doc. Call after `record:` is parsed (the trace
// site defaults to record.site). label: the " (variant x)" suffix of the key paths. variants:
// the file's variant names in file order ({"default"} without `variants:`), for `compare:`,
// since a variant's own node does not know its siblings; empty when they are not known (a
// resolved scenario: compare then names its source's variants, taken as written).
void ParseRenderSection(const YamlReader& r, const YAML::Node& doc, const std::string& label, const mjModel* m,
                        const std::vector<std::string>& variants, Scenario& s);

// Writes the resolved `render` key into an open YAML map.
void WriteRenderSection(YAML::Emitter& out, const RenderSpec& spec);

}  // namespace xstiff
