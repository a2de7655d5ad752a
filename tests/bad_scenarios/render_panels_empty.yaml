# `render.panels: []` would draw no panel: that is `phase_panels: false`, or leave the key out.
model: ../../models/double_pendulum.xml
stiffness: {law: diagonal, k: 50}
render: {panels: []}
