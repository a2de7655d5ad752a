<!-- A generic 7-DoF serial arm (alternating z/y hinge axes, Panda-like link lengths and masses)
     for benchmarks and tests that need more than two joints. Not the Panda: models/panda.xml
     is built from the checked reference facts. -->
<mujoco model="seven_dof_arm">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="RK4"/>
  <default>
    <joint type="hinge" damping="0"/>
    <geom type="capsule" size="0.04" contype="0" conaffinity="0" density="0" rgba="0.8 0.8 0.8 1"/>
  </default>
  <worldbody>
    <body name="l1" pos="0 0 0.333">
      <joint name="j1" axis="0 0 1"/>
      <inertial pos="0 -0.03 -0.07" mass="4.97" diaginertia="0.70 0.70 0.009"/>
      <geom fromto="0 0 -0.2 0 0 0"/>
      <body name="l2">
        <joint name="j2" axis="0 1 0"/>
        <inertial pos="0 0 0.15" mass="0.65" diaginertia="0.008 0.028 0.025"/>
        <geom fromto="0 0 0 0 0 0.316"/>
        <body name="l3" pos="0 0 0.316">
          <joint name="j3" axis="0 0 1"/>
          <inertial pos="0.04 0.03 -0.07" mass="3.23" diaginertia="0.037 0.036 0.01"/>
          <geom fromto="0 0 0 0.0825 0 0"/>
          <body name="l4" pos="0.0825 0 0">
            <joint name="j4" axis="0 -1 0"/>
            <inertial pos="-0.05 0 0.1" mass="3.59" diaginertia="0.026 0.02 0.028"/>
            <geom fromto="0 0 0 -0.0825 0 0.384"/>
            <body name="l5" pos="-0.0825 0 0.384">
              <joint name="j5" axis="0 0 1"/>
              <inertial pos="0 0.04 -0.1" mass="1.23" diaginertia="0.035 0.029 0.009"/>
              <geom fromto="0 0 -0.1 0 0 0"/>
              <body name="l6">
                <joint name="j6" axis="0 -1 0"/>
                <inertial pos="0.05 0 0" mass="1.67" diaginertia="0.002 0.004 0.005"/>
                <geom fromto="0 0 0 0.088 0 0"/>
                <body name="l7" pos="0.088 0 0">
                  <joint name="j7" axis="0 0 -1"/>
                  <inertial pos="0 0 -0.05" mass="0.74" diaginertia="0.013 0.01 0.008"/>
                  <geom fromto="0 0 0 0 0 -0.107"/>
                  <site name="ee" pos="0 0 -0.107" size="0.02"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
