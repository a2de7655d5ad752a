<!-- Franka Emika Panda (FER) arm without hand, from the checked facts in
     shared/reference/panda.md (docs/models.md, section "models/panda.xml").
     - Body frames: the menagerie / franka_ros chain (§2) = the official Craig DH frames (§1, §8).
     - Inertials: Gaz et al. 2019 identified p̂ = franka_ros inertial.yaml = menagerie (§4),
       full precision, fullinertia order ixx iyy izz ixy ixz iyz, about the COM.
     - Geoms: Franka's own self-collision capsules (§5), massless, contact disabled
       (contype = conaffinity = 0): they show the arm, they do not collide.
     - No armature, damping or friction: the robot's internal controller (lib/robot/) supplies
       its own damping. Site `ee` is the flange (link8 origin, 0.107 m along link7's z).
     - q = 0 violates joint4's range: start from keyframe `home` or `ready`.
     - <custom> holds the Panda's interface limits (§3) and the joint impedance the libfranka
       examples set (franka_interface.md), read by lib/robot/velocity_interface. -->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.001" integrator="Euler"/>

  <custom>
    <numeric name="franka_velocity_limit" data="2.175 2.175 2.175 2.175 2.61 2.61 2.61"/>
    <numeric name="franka_acceleration_limit" data="15 7.5 10 12.5 15 20 20"/>
    <numeric name="franka_jerk_limit" data="7500 3750 5000 6250 7500 10000 10000"/>
    <numeric name="franka_torque_limit" data="87 87 87 87 12 12 12"/>
    <numeric name="franka_joint_impedance" data="3000 3000 3000 2500 2500 2000 2000"/>
  </custom>

  <default>
    <joint type="hinge" axis="0 0 1" armature="0" damping="0" frictionloss="0"/>
    <geom type="capsule" contype="0" conaffinity="0" density="0" rgba="0.95 0.95 0.95 1"/>
    <site size="0.01" rgba="1 0 0 1"/>
  </default>

  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.05" rgba="0.4 0.45 0.5 1"/>
    <body name="link0">
      <inertial pos="-0.041018 -0.00014 0.049974" mass="0.629769"
                fullinertia="0.00315 0.00388 0.004285 8.2904e-07 0.00015 8.2299e-06"/>
      <geom fromto="-0.09 0 0.06 -0.06 0 0.06" size="0.06"/>
      <body name="link1" pos="0 0 0.333">
        <joint name="joint1" range="-2.8973 2.8973"/>
        <inertial pos="0.003875 0.002081 -0.04762" mass="4.970684"
                  fullinertia="0.70337 0.70661 0.009117 -0.000139 0.006772 0.019169"/>
        <geom fromto="0 0 -0.333 0 0 -0.05" size="0.06"/>
        <body name="link2" quat="1 -1 0 0">
          <joint name="joint2" range="-1.7628 1.7628"/>
          <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926"
                    fullinertia="0.007962 0.02811 0.025995 -0.003925 0.010254 0.000704"/>
          <geom fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
          <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
            <joint name="joint3" range="-2.8973 2.8973"/>
            <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604"
                      fullinertia="0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805"/>
            <geom fromto="0 0 -0.22 0 0 -0.07" size="0.06"/>
            <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
              <joint name="joint4" range="-3.0718 -0.0698"/>
              <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895"
                        fullinertia="0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641"/>
              <geom fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <joint name="joint5" range="-2.8973 2.8973"/>
                <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946"
                          fullinertia="0.035549 0.029474 0.008627 -0.002117 -0.004037 0.000229"/>
                <geom fromto="0 0 -0.31 0 0 -0.21" size="0.06"/>
                <geom fromto="0 0.08 -0.2 0 0.08 -0.06" size="0.025"/>
                <body name="link6" quat="1 1 0 0">
                  <joint name="joint6" range="-0.0175 3.7525"/>
                  <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555"
                            fullinertia="0.001964 0.004354 0.005433 0.000109 -0.001158 0.000341"/>
                  <geom fromto="0 0 -0.07 0 0 0.01" size="0.05"/>
                  <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                    <joint name="joint7" range="-2.8973 2.8973"/>
                    <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522"
                              fullinertia="0.012516 0.010027 0.004815 -0.000428 -0.001196 -0.000741"/>
                    <geom fromto="0 0 -0.06 0 0 0.08" size="0.04"/>
                    <geom fromto="0.0388909 0.0388909 0.082 0.0459619 0.0459619 0.082" size="0.03"/>
                    <!-- the flange frame (link8): no rotation relative to link7 -->
                    <site name="ee" pos="0 0 0.107"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <!-- the menagerie's home key -->
    <key name="home" qpos="0 0 0 -1.57079 0 1.57079 -0.7853"/>
    <!-- q_ready of panda.md §7, the pose of the push probe -->
    <key name="ready" qpos="0 -0.785 0 -2.356 0 1.571 0.785"/>
  </keyframe>
</mujoco>
