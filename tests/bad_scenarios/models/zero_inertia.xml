<mujoco>
  <worldbody>
    <body name="link1"><joint name="joint1" axis="0 1 0"/>
      <inertial pos="0 0 -0.1" mass="1" diaginertia="0 0 0"/>
      <site name="ee"/>
    </body>
  </worldbody>
</mujoco>
