<mujoco>
  <worldbody>
    <body name="link1"><joint name="joint1" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02" density="0"/>
      <site name="ee"/>
    </body>
  </worldbody>
</mujoco>
