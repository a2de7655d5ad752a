# Reference frames for docs/rendering.md: Fig. 2's coupled and diagonal stiffness side by side.
# Regenerate the committed PNGs with (from the repository root, after building into build/):
#   build/bin/xstiff run docs/render_examples/fig02_compare.yaml --render --out /tmp/xstiff_ref &&
#   cp /tmp/xstiff_ref/fig02_compare/compare/frames/frame_00045.png docs/render_examples/compare_frame.png &&
#   cp /tmp/xstiff_ref/fig02_compare/phase_compare.png docs/render_examples/phase_compare.png
name: fig02_compare
description: Fig. 2 setup (no gravity, Coriolis cancelled, λ = 50), 3 s, rendered side by side.
model: ../../models/double_pendulum.xml
duration: 3.0
gravity: false
cancel_bias: true
initial: {q: [0, 0], qd: [3, -2]}
render:
  fps: 15
  width: 960
  height: 540
  camera: {lookat: [0, 0, -0.35], distance: 1.7, azimuth: 90, elevation: -5}
  shadows: true
  layout: compare
  compare: [coupled, uncoupled]
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
