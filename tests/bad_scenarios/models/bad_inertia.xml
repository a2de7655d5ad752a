<mujoco>
  <worldbody>
    <body name="link1"><joint name="joint1" axis="0 1 0"/>
      <!-- violates the triangle inequality: 0.1 + 0.1 < 1 -->
      <inertial pos="0 0 -0.1" mass="1" diaginertia="0.1 0.1 1"/>
      <site name="ee"/>
    </body>
  </worldbody>
</mujoco>
