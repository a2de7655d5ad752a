<!-- models/double_pendulum.xml with its stiffness in <custom> (docs/stiffness.md): the fixed
     coupled K = λ·M(q_ref), λ = 50 1/s², at q_ref = 0 (hanging). Every mode of
     M δ̈ + λ·M δ = 0 has ω = √λ ≈ 7.071 rad/s, so with gravity off both joints oscillate at √λ. -->
<mujoco model="double_pendulum_stiff">
  <include file="../../models/double_pendulum.xml"/>
  <custom>
    <text    name="xstiff_law"    data="scaled_inertia"/>
    <numeric name="xstiff_lambda" data="50"/>
    <text    name="xstiff_mode"   data="fixed"/>
    <text    name="xstiff_joints" data="joint1 joint2"/>
    <numeric name="xstiff_q_ref"  size="2" data="0 0"/>
  </custom>
</mujoco>
