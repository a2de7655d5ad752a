<!-- Elastic double pendulum of Table 1 (Ossadnik & Haddadin; parameters of Haddadin et al. 2012).
     Planar in the x-z plane, both hinges about world y, q = 0 hanging straight down.
     Assumption (the paper is silent): each link's centre of mass is at its middle and J is the
     inertia about that centre around the hinge axis (y). The two inertias about the other axes
     only need to be physically valid: motion stays in the plane. No damping, friction, armature
     or contacts: the stiffness plugin adds the only joint forces. -->
<mujoco model="double_pendulum">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.81"/>

  <default>
    <joint type="hinge" axis="0 1 0" damping="0" armature="0" frictionloss="0"/>
    <geom type="capsule" size="0.02" contype="0" conaffinity="0" density="0"/>
  </default>

  <worldbody>
    <light pos="0 -1.5 1.0" dir="0 1 -0.5"/>
    <geom name="base" type="box" size="0.05 0.05 0.02" pos="0 0 0.02" rgba="0.3 0.3 0.3 1"/>
    <body name="link1" pos="0 0 0">
      <joint name="joint1"/>
      <!-- m1 = 5 kg, J1 = 0.0453 kg m^2 about the COM around y, l1 = 0.34 m -->
      <inertial pos="0 0 -0.17" mass="5" diaginertia="0.0453 0.0453 0.002"/>
      <geom name="link1" fromto="0 0 0 0 0 -0.34" rgba="0.85 0.45 0.1 1"/>
      <body name="link2" pos="0 0 -0.34">
        <joint name="joint2"/>
        <!-- m2 = 4.6 kg, J2 = 0.0492 kg m^2, l2 = 0.34 m -->
        <inertial pos="0 0 -0.17" mass="4.6" diaginertia="0.0492 0.0492 0.002"/>
        <geom name="link2" fromto="0 0 0 0 0 -0.34" rgba="0.1 0.45 0.85 1"/>
        <site name="ee" pos="0 0 -0.34" size="0.025" rgba="0.9 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
