<!-- Shoulder/elbow arm of Table 2 (paper §5.2, Fig. 9b): three links, three hinges.
     joint1 shoulder internal rotation about the upper-arm axis (world x), joint2 shoulder
     adduction and joint3 elbow extension about parallel horizontal axes (world -y) normal to
     the arm's vertical x-z plane; the short link 1 (0.1 m) sits between joints 1 and 2.
     q = 0 stretches the arm along +x (horizontal, to the side); q0 = [0, 0, pi/2] bends the
     elbow 90 deg with the forearm pointing up (+z). With every body symmetric about the x-z
     plane of joint 1's axis, M(q) = [* 0 0; 0 * *; 0 * *] in every pose (tests/ocp_shoulder_model_test.cc).
     Assumptions (the paper is silent): centres of mass at the links' middles; the first
     principal inertia of Table 2 is about the link's long axis (x), the other two about the
     transverse axes; no damping, friction, armature, limits or contacts. -->
<mujoco model="shoulder_arm">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.81"/>

  <default>
    <joint type="hinge" damping="0" armature="0" frictionloss="0"/>
    <geom type="capsule" size="0.025" contype="0" conaffinity="0" density="0"/>
  </default>

  <worldbody>
    <light pos="0.3 -1.5 1.2" dir="0 1 -0.6"/>
    <geom name="torso" type="box" size="0.05 0.1 0.2" pos="-0.07 0 -0.15" rgba="0.3 0.3 0.3 1"/>
    <body name="link1" pos="0 0 0">
      <!-- shoulder internal rotation about the upper-arm axis -->
      <joint name="shoulder_rotation" axis="1 0 0"/>
      <!-- m1 = 4.6 kg, J1 = (0.028, 0.0457, 0.0457) kg m^2, l1 = 0.1 m -->
      <inertial pos="0.05 0 0" mass="4.6" diaginertia="0.028 0.0457 0.0457"/>
      <geom name="link1" fromto="0 0 0 0.1 0 0" rgba="0.5 0.5 0.5 1"/>
      <body name="link2" pos="0.1 0 0">
        <!-- shoulder adduction; positive q2 raises the upper arm -->
        <joint name="shoulder_adduction" axis="0 -1 0"/>
        <!-- m2 = 4.6 kg, J2 = (0.028, 0.0457, 0.0457) kg m^2, l2 = 0.34 m -->
        <inertial pos="0.17 0 0" mass="4.6" diaginertia="0.028 0.0457 0.0457"/>
        <geom name="link2" fromto="0 0 0 0.34 0 0" rgba="0.85 0.45 0.1 1"/>
        <body name="link3" pos="0.34 0 0">
          <!-- elbow; positive q3 turns the forearm up, q3 = pi/2 is the 90 deg elbow of q0 -->
          <joint name="elbow" axis="0 -1 0"/>
          <!-- m3 = 5 kg, J3 = (0.03, 0.0497, 0.0497) kg m^2, l3 = 0.34 m -->
          <inertial pos="0.17 0 0" mass="5" diaginertia="0.03 0.0497 0.0497"/>
          <geom name="link3" fromto="0 0 0 0.34 0 0" rgba="0.1 0.45 0.85 1"/>
          <site name="ee" pos="0.34 0 0" size="0.03" rgba="0.9 0.1 0.1 1"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
