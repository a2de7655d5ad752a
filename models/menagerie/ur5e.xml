<!--
  Adapted for MuJoCo 2.2.2 by xstiff adapt, without meshes, from ur5e.xml. Changes (input line: element: action: what):
    4: <option>: map: integrator implicitfast -> implicit (2.2.2's implicit also differentiates the Coriolis terms that implicitfast skips; an xstiff scenario sets its own integrator anyway, RK4 by default)
    40: <mesh file="base_0.obj">: remove: asset read from a file
    41: <mesh file="base_1.obj">: remove: asset read from a file
    42: <mesh file="shoulder_0.obj">: remove: asset read from a file
    43: <mesh file="shoulder_1.obj">: remove: asset read from a file
    44: <mesh file="shoulder_2.obj">: remove: asset read from a file
    45: <mesh file="upperarm_0.obj">: remove: asset read from a file
    46: <mesh file="upperarm_1.obj">: remove: asset read from a file
    47: <mesh file="upperarm_2.obj">: remove: asset read from a file
    48: <mesh file="upperarm_3.obj">: remove: asset read from a file
    49: <mesh file="forearm_0.obj">: remove: asset read from a file
    50: <mesh file="forearm_1.obj">: remove: asset read from a file
    51: <mesh file="forearm_2.obj">: remove: asset read from a file
    52: <mesh file="forearm_3.obj">: remove: asset read from a file
    53: <mesh file="wrist1_0.obj">: remove: asset read from a file
    54: <mesh file="wrist1_1.obj">: remove: asset read from a file
    55: <mesh file="wrist1_2.obj">: remove: asset read from a file
    56: <mesh file="wrist2_0.obj">: remove: asset read from a file
    57: <mesh file="wrist2_1.obj">: remove: asset read from a file
    58: <mesh file="wrist2_2.obj">: remove: asset read from a file
    59: <mesh file="wrist3.obj">: remove: asset read from a file
    64: <body name="base">: remove: 2 mesh geom(s)
    64: <body name="base">: add: display geoms in place of its meshes (no contacts, no mass)
    68: <body name="shoulder_link">: remove: 3 mesh geom(s)
    68: <body name="shoulder_link">: map: 1 geom(s) from group 3 to group 1: without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default (group is display only: contacts and inertia unchanged)
    75: <body name="upper_arm_link">: remove: 4 mesh geom(s)
    75: <body name="upper_arm_link">: map: 2 geom(s) from group 3 to group 1: without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default (group is display only: contacts and inertia unchanged)
    84: <body name="forearm_link">: remove: 4 mesh geom(s)
    84: <body name="forearm_link">: map: 2 geom(s) from group 3 to group 1: without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default (group is display only: contacts and inertia unchanged)
    93: <body name="wrist_1_link">: remove: 3 mesh geom(s)
    93: <body name="wrist_1_link">: map: 1 geom(s) from group 3 to group 1: without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default (group is display only: contacts and inertia unchanged)
    100: <body name="wrist_2_link">: remove: 3 mesh geom(s)
    100: <body name="wrist_2_link">: map: 2 geom(s) from group 3 to group 1: without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default (group is display only: contacts and inertia unchanged)
    108: <body name="wrist_3_link">: remove: 1 mesh geom(s)
    108: <body name="wrist_3_link">: map: 1 geom(s) from group 3 to group 1: without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default (group is display only: contacts and inertia unchanged)
  -->
<mujoco model="ur5e">
    <compiler angle="radian" meshdir="assets" autolimits="true"/>
    <option integrator="implicit"/>
    <default>
        <default class="ur5e">
            <material specular="0.5" shininess="0.25"/>
            <joint axis="0 1 0" range="-6.28319 6.28319" armature="0.1"/>
            <general gaintype="fixed" biastype="affine" ctrlrange="-6.2831 6.2831" gainprm="2000" biasprm="0 -2000 -400" forcerange="-150 150"/>
            <default class="size3">
                <default class="size3_limited">
                    <joint range="-3.1415 3.1415"/>
                    <general ctrlrange="-3.1415 3.1415"/>
                </default>
            </default>
            <default class="size1">
                <general gainprm="500" biasprm="0 -500 -100" forcerange="-28 28"/>
            </default>
            <default class="visual">
                <geom type="mesh" contype="0" conaffinity="0" group="2"/>
            </default>
            <default class="collision">
                <geom type="capsule" group="3"/>
                <default class="eef_collision">
                    <geom type="cylinder"/>
                </default>
            </default>
            <site size="0.001" rgba="0.5 0.5 0.5 0.3" group="4"/>
        </default>
    </default>
    <asset>
        <material class="ur5e" name="black" rgba="0.033 0.033 0.033 1"/>
        <material class="ur5e" name="jointgray" rgba="0.278 0.278 0.278 1"/>
        <material class="ur5e" name="linkgray" rgba="0.82 0.82 0.82 1"/>
        <material class="ur5e" name="urblue" rgba="0.49 0.678 0.8 1"/>
    </asset>
    <worldbody>
        <light name="spotlight" mode="targetbodycom" target="wrist_2_link" pos="0 -1 2"/>
        <body name="base" quat="0 0 0 -1" childclass="ur5e">
            <geom type="capsule" fromto="0 0 0 0 0 0.163" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
            <inertial mass="4.0" pos="0 0 0" diaginertia="0.00443333156 0.00443333156 0.0072"/>
            <body name="shoulder_link" pos="0 0 0.163">
                <inertial mass="3.7" pos="0 0 0" diaginertia="0.0102675 0.0102675 0.00666"/>
                <joint name="shoulder_pan_joint" class="size3" axis="0 0 1"/>
                <geom class="collision" size="0.06 0.06" pos="0 0 -0.04" group="1"/>
                <body name="upper_arm_link" pos="0 0.138 0" quat="1 0 1 0">
                    <inertial mass="8.393" pos="0 0 0.2125" diaginertia="0.133886 0.133886 0.0151074"/>
                    <joint name="shoulder_lift_joint" class="size3"/>
                    <geom class="collision" pos="0 -0.04 0" quat="1 1 0 0" size="0.06 0.06" group="1"/>
                    <geom class="collision" size="0.05 0.2" pos="0 0 0.2" group="1"/>
                    <body name="forearm_link" pos="0 -0.131 0.425">
                        <inertial mass="2.275" pos="0 0 0.196" diaginertia="0.0311796 0.0311796 0.004095"/>
                        <joint name="elbow_joint" class="size3_limited"/>
                        <geom class="collision" pos="0 0.08 0" quat="1 1 0 0" size="0.055 0.06" group="1"/>
                        <geom class="collision" size="0.038 0.19" pos="0 0 0.2" group="1"/>
                        <body name="wrist_1_link" pos="0 0 0.392" quat="1 0 1 0">
                            <inertial mass="1.219" pos="0 0.127 0" diaginertia="0.0025599 0.0025599 0.0021942"/>
                            <joint name="wrist_1_joint" class="size1"/>
                            <geom class="collision" pos="0 0.05 0" quat="1 1 0 0" size="0.04 0.07" group="1"/>
                            <body name="wrist_2_link" pos="0 0.127 0">
                                <inertial mass="1.219" pos="0 0 0.1" diaginertia="0.0025599 0.0025599 0.0021942"/>
                                <joint name="wrist_2_joint" axis="0 0 1" class="size1"/>
                                <geom class="collision" size="0.04 0.06" pos="0 0 0.04" group="1"/>
                                <geom class="collision" pos="0 0.02 0.1" quat="1 1 0 0" size="0.04 0.04" group="1"/>
                                <body name="wrist_3_link" pos="0 0 0.1">
                                    <inertial mass="0.1889" pos="0 0.0771683 0" quat="1 0 0 1" diaginertia="0.000132134 9.90863e-05 9.90863e-05"/>
                                    <joint name="wrist_3_joint" class="size1"/>
                                    <geom class="eef_collision" pos="0 0.08 0" quat="1 1 0 0" size="0.04 0.02" group="1"/>
                                    <site name="attachment_site" pos="0 0.1 0" quat="-1 1 0 0"/>
                                </body>
                            </body>
                        </body>
                    </body>
                </body>
            </body>
        </body>
    </worldbody>
    <actuator>
        <general class="size3" name="shoulder_pan" joint="shoulder_pan_joint"/>
        <general class="size3" name="shoulder_lift" joint="shoulder_lift_joint"/>
        <general class="size3_limited" name="elbow" joint="elbow_joint"/>
        <general class="size1" name="wrist_1" joint="wrist_1_joint"/>
        <general class="size1" name="wrist_2" joint="wrist_2_joint"/>
        <general class="size1" name="wrist_3" joint="wrist_3_joint"/>
    </actuator>
    <keyframe>
        <key name="home" qpos="-1.5708 -1.5708 1.5708 -1.5708 -1.5708 0" ctrl="-1.5708 -1.5708 1.5708 -1.5708 -1.5708 0"/>
    </keyframe>
</mujoco>
