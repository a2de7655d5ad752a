// The folder a CLI fuzzer input runs in (fuzz/cli_fuzzer.cc): a small model, short scenarios,
// a batch's outputs for `report`, `merge` and `--resume`, a broken scenario and a FIFO. Short
// on purpose: one run of the fixtures takes well under a second even under ASan.
#pragma once

namespace xstiff::fuzz {

// s.yaml: one run; scenarios/two.yaml: two runs and a comparison; bad.yaml: refused at load.
inline constexpr const char* kOneRunScenario = R"(# cli_fuzzer fixture: one short run
description: one short run of the double pendulum
model: m.xml
duration: 0.05
timestep: 0.001
initial: {q: [0.1, 0], qd: [1, -1]}
variants:
  diagonal:
    stiffness: {law: diagonal, k: 50}
)";

inline constexpr const char* kTwoRunScenario = R"(# cli_fuzzer fixture: two short runs and a comparison
description: coupled and diagonal stiffness, short
model: ../m.xml
duration: 0.05
timestep: 0.001
gravity: true
initial: {q: [0.1, 0], qd: [1, -1]}
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: fixed}
    expect:
      energy_drift: {max: 1.0}
  diagonal:
    stiffness: {law: diagonal, k: 50}
)";

inline constexpr const char* kBadScenario = R"(# cli_fuzzer fixture: refused at load (unknown key)
model: m.xml
duration: 0.05
stifness: {law: diagonal, k: 50}
)";

}  // namespace xstiff::fuzz
