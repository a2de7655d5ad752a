<!--
  Adapted for MuJoCo 2.2.2 by xstiff adapt, without meshes, from panda.xml. Changes (input line: element: action: what):
    47: <mesh name="link0_c">: remove: asset read from a file
    48: <mesh name="link1_c">: remove: asset read from a file
    49: <mesh name="link2_c">: remove: asset read from a file
    50: <mesh name="link3_c">: remove: asset read from a file
    51: <mesh name="link4_c">: remove: asset read from a file
    52: <mesh name="link5_c0">: remove: asset read from a file
    53: <mesh name="link5_c1">: remove: asset read from a file
    54: <mesh name="link5_c2">: remove: asset read from a file
    55: <mesh name="link6_c">: remove: asset read from a file
    56: <mesh name="link7_c">: remove: asset read from a file
    57: <mesh name="hand_c">: remove: asset read from a file
    60: <mesh file="link0_0.obj">: remove: asset read from a file
    61: <mesh file="link0_1.obj">: remove: asset read from a file
    62: <mesh file="link0_2.obj">: remove: asset read from a file
    63: <mesh file="link0_3.obj">: remove: asset read from a file
    64: <mesh file="link0_4.obj">: remove: asset read from a file
    65: <mesh file="link0_5.obj">: remove: asset read from a file
    66: <mesh file="link0_7.obj">: remove: asset read from a file
    67: <mesh file="link0_8.obj">: remove: asset read from a file
    68: <mesh file="link0_9.obj">: remove: asset read from a file
    69: <mesh file="link0_10.obj">: remove: asset read from a file
    70: <mesh file="link0_11.obj">: remove: asset read from a file
    71: <mesh file="link1.obj">: remove: asset read from a file
    72: <mesh file="link2.obj">: remove: asset read from a file
    73: <mesh file="link3_0.obj">: remove: asset read from a file
    74: <mesh file="link3_1.obj">: remove: asset read from a file
    75: <mesh file="link3_2.obj">: remove: asset read from a file
    76: <mesh file="link3_3.obj">: remove: asset read from a file
    77: <mesh file="link4_0.obj">: remove: asset read from a file
    78: <mesh file="link4_1.obj">: remove: asset read from a file
    79: <mesh file="link4_2.obj">: remove: asset read from a file
    80: <mesh file="link4_3.obj">: remove: asset read from a file
    81: <mesh file="link5_0.obj">: remove: asset read from a file
    82: <mesh file="link5_1.obj">: remove: asset read from a file
    83: <mesh file="link5_2.obj">: remove: asset read from a file
    84: <mesh file="link6_0.obj">: remove: asset read from a file
    85: <mesh file="link6_1.obj">: remove: asset read from a file
    86: <mesh file="link6_2.obj">: remove: asset read from a file
    87: <mesh file="link6_3.obj">: remove: asset read from a file
    88: <mesh file="link6_4.obj">: remove: asset read from a file
    89: <mesh file="link6_5.obj">: remove: asset read from a file
    90: <mesh file="link6_6.obj">: remove: asset read from a file
    91: <mesh file="link6_7.obj">: remove: asset read from a file
    92: <mesh file="link6_8.obj">: remove: asset read from a file
    93: <mesh file="link6_9.obj">: remove: asset read from a file
    94: <mesh file="link6_10.obj">: remove: asset read from a file
    95: <mesh file="link6_11.obj">: remove: asset read from a file
    96: <mesh file="link6_12.obj">: remove: asset read from a file
    97: <mesh file="link6_13.obj">: remove: asset read from a file
    98: <mesh file="link6_14.obj">: remove: asset read from a file
    99: <mesh file="link6_15.obj">: remove: asset read from a file
    100: <mesh file="link6_16.obj">: remove: asset read from a file
    101: <mesh file="link7_0.obj">: remove: asset read from a file
    102: <mesh file="link7_1.obj">: remove: asset read from a file
    103: <mesh file="link7_2.obj">: remove: asset read from a file
    104: <mesh file="link7_3.obj">: remove: asset read from a file
    105: <mesh file="link7_4.obj">: remove: asset read from a file
    106: <mesh file="link7_5.obj">: remove: asset read from a file
    107: <mesh file="link7_6.obj">: remove: asset read from a file
    108: <mesh file="link7_7.obj">: remove: asset read from a file
    109: <mesh file="hand_0.obj">: remove: asset read from a file
    110: <mesh file="hand_1.obj">: remove: asset read from a file
    111: <mesh file="hand_2.obj">: remove: asset read from a file
    112: <mesh file="hand_3.obj">: remove: asset read from a file
    113: <mesh file="hand_4.obj">: remove: asset read from a file
    114: <mesh file="finger_0.obj">: remove: asset read from a file
    115: <mesh file="finger_1.obj">: remove: asset read from a file
    120: <body name="link0">: remove: 12 mesh geom(s)
    120: <body name="link0">: add: display geoms in place of its meshes (no contacts, no mass)
    135: <body name="link1">: remove: 2 mesh geom(s)
    135: <body name="link1">: add: display geoms in place of its meshes (no contacts, no mass)
    141: <body name="link2">: remove: 2 mesh geom(s)
    141: <body name="link2">: add: display geoms in place of its meshes (no contacts, no mass)
    147: <body name="link3">: remove: 5 mesh geom(s)
    147: <body name="link3">: add: display geoms in place of its meshes (no contacts, no mass)
    156: <body name="link4">: remove: 5 mesh geom(s)
    156: <body name="link4">: add: display geoms in place of its meshes (no contacts, no mass)
    165: <body name="link5">: remove: 6 mesh geom(s)
    165: <body name="link5">: add: display geoms in place of its meshes (no contacts, no mass)
    175: <body name="link6">: remove: 18 mesh geom(s)
    175: <body name="link6">: add: display geoms in place of its meshes (no contacts, no mass)
    197: <body name="link7">: remove: 9 mesh geom(s)
    197: <body name="link7">: add: display geoms in place of its meshes (no contacts, no mass)
    211: <body name="hand">: remove: 6 mesh geom(s)
    211: <body name="hand">: add: display geoms in place of its meshes (no contacts, no mass)
    220: <body name="left_finger">: remove: 3 mesh geom(s)
    220: <body name="left_finger">: map: 5 geom(s) from group 3 to group 1: without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default (group is display only: contacts and inertia unchanged)
    233: <body name="right_finger">: remove: 3 mesh geom(s)
    233: <body name="right_finger">: map: 5 geom(s) from group 3 to group 1: without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default (group is display only: contacts and inertia unchanged)
  -->
<mujoco model="panda">
    <compiler angle="radian" meshdir="assets" autolimits="true"/>
    <option integrator="implicit"/>
    <default>
        <default class="panda">
            <material specular="0.5" shininess="0.25"/>
            <joint armature="0.1" damping="1" axis="0 0 1" range="-2.8973 2.8973"/>
            <general dyntype="none" biastype="affine" ctrlrange="-2.8973 2.8973" forcerange="-87 87"/>
            <default class="finger">
                <joint axis="0 1 0" type="slide" range="0 0.04"/>
            </default>
            <default class="visual">
                <geom type="mesh" contype="0" conaffinity="0" group="2"/>
            </default>
            <default class="collision">
                <geom type="mesh" group="3"/>
                <default class="fingertip_pad_collision_1">
                    <geom type="box" size="0.0085 0.004 0.0085" pos="0 0.0055 0.0445"/>
                </default>
                <default class="fingertip_pad_collision_2">
                    <geom type="box" size="0.003 0.002 0.003" pos="0.0055 0.002 0.05"/>
                </default>
                <default class="fingertip_pad_collision_3">
                    <geom type="box" size="0.003 0.002 0.003" pos="-0.0055 0.002 0.05"/>
                </default>
                <default class="fingertip_pad_collision_4">
                    <geom type="box" size="0.003 0.002 0.0035" pos="0.0055 0.002 0.0395"/>
                </default>
                <default class="fingertip_pad_collision_5">
                    <geom type="box" size="0.003 0.002 0.0035" pos="-0.0055 0.002 0.0395"/>
                </default>
            </default>
        </default>
    </default>
    <asset>
        <material class="panda" name="white" rgba="1 1 1 1"/>
        <material class="panda" name="off_white" rgba="0.901961 0.921569 0.929412 1"/>
        <material class="panda" name="black" rgba="0.25 0.25 0.25 1"/>
        <material class="panda" name="green" rgba="0 1 0 1"/>
        <material class="panda" name="light_blue" rgba="0.039216 0.541176 0.780392 1"/>
        <!-- Collision meshes -->
        <!-- Visual meshes -->
    </asset>
    <worldbody>
        <light name="top" pos="0 0 2" mode="trackcom"/>
        <body name="link0" childclass="panda">
            <geom type="capsule" fromto="0 0 0 0 0 0.333" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
            <inertial mass="0.629769" pos="-0.041018 -0.00014 0.049974" fullinertia="0.00315 0.00388 0.004285 8.2904e-7 0.00015 8.2299e-6"/>
            <body name="link1" pos="0 0 0.333">
                <geom type="sphere" size="0.040000000000000001" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                <inertial mass="4.970684" pos="0.003875 0.002081 -0.04762" fullinertia="0.70337 0.70661 0.0091170 -0.00013900 0.0067720 0.019169"/>
                <joint name="joint1"/>
                <body name="link2" quat="1 -1 0 0">
                    <geom type="capsule" fromto="0 0 0 0 -0.316 0" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                    <inertial mass="0.646926" pos="-0.003141 -0.02872 0.003495" fullinertia="0.0079620 2.8110e-2 2.5995e-2 -3.925e-3 1.0254e-2 7.04e-4"/>
                    <joint name="joint2" range="-1.7628 1.7628"/>
                    <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
                        <geom type="capsule" fromto="0 0 0 0.0825 0 0" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                        <joint name="joint3"/>
                        <inertial mass="3.228604" pos="2.7518e-2 3.9252e-2 -6.6502e-2" fullinertia="3.7242e-2 3.6155e-2 1.083e-2 -4.761e-3 -1.1396e-2 -1.2805e-2"/>
                        <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
                            <geom type="capsule" fromto="0 0 0 -0.0825 0.384 0" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                            <inertial mass="3.587895" pos="-5.317e-2 1.04419e-1 2.7454e-2" fullinertia="2.5853e-2 1.9552e-2 2.8323e-2 7.796e-3 -1.332e-3 8.641e-3"/>
                            <joint name="joint4" range="-3.0718 -0.0698"/>
                            <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                                <geom type="sphere" size="0.040000000000000001" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                                <inertial mass="1.225946" pos="-1.1953e-2 4.1065e-2 -3.8437e-2" fullinertia="3.5549e-2 2.9474e-2 8.627e-3 -2.117e-3 -4.037e-3 2.29e-4"/>
                                <joint name="joint5"/>
                                <body name="link6" quat="1 1 0 0">
                                    <geom type="capsule" fromto="0 0 0 0.088 0 0" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                                    <inertial mass="1.666555" pos="6.0149e-2 -1.4117e-2 -1.0517e-2" fullinertia="1.964e-3 4.354e-3 5.433e-3 1.09e-4 -1.158e-3 3.41e-4"/>
                                    <joint name="joint6" range="-0.0175 3.7525"/>
                                    <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                                        <geom type="capsule" fromto="0 0 0 0 0 0.107" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                                        <inertial mass="7.35522e-01" pos="1.0517e-2 -4.252e-3 6.1597e-2" fullinertia="1.2516e-2 1.0027e-2 4.815e-3 -4.28e-4 -1.196e-3 -7.41e-4"/>
                                        <joint name="joint7"/>
                                        <body name="link8" pos="0 0 0.107">
                                            <body name="hand" quat="0.9238795 0 0 -0.3826834">
                                                <geom type="capsule" fromto="0 0 0 0 0 0.0584" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                                                <geom type="capsule" fromto="0 0 0 0 0 0.0584" size="0.02" class="main" contype="0" conaffinity="0" group="1" rgba="0.7 0.7 0.7 1"/>
                                                <inertial mass="0.73" pos="-0.01 0 0.03" diaginertia="0.001 0.0025 0.0017"/>
                                                <body name="left_finger" pos="0 0 0.0584">
                                                    <inertial mass="0.015" pos="0 0 0" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
                                                    <joint name="finger_joint1" class="finger"/>
                                                    <geom class="fingertip_pad_collision_1" group="1"/>
                                                    <geom class="fingertip_pad_collision_2" group="1"/>
                                                    <geom class="fingertip_pad_collision_3" group="1"/>
                                                    <geom class="fingertip_pad_collision_4" group="1"/>
                                                    <geom class="fingertip_pad_collision_5" group="1"/>
                                                </body>
                                                <body name="right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                                                    <inertial mass="0.015" pos="0 0 0" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
                                                    <joint name="finger_joint2" class="finger"/>
                                                    <geom class="fingertip_pad_collision_1" group="1"/>
                                                    <geom class="fingertip_pad_collision_2" group="1"/>
                                                    <geom class="fingertip_pad_collision_3" group="1"/>
                                                    <geom class="fingertip_pad_collision_4" group="1"/>
                                                    <geom class="fingertip_pad_collision_5" group="1"/>
                                                </body>
                                            </body>
                                        </body>
                                    </body>
                                </body>
                            </body>
                        </body>
                    </body>
                </body>
            </body>
        </body>
    </worldbody>
    <contact>
        <exclude body1="link7" body2="link8"/>
    </contact>
    <tendon>
        <fixed name="split">
            <joint joint="finger_joint1" coef="0.5"/>
            <joint joint="finger_joint2" coef="0.5"/>
        </fixed>
    </tendon>
    <equality>
        <joint joint1="finger_joint1" joint2="finger_joint2" solimp="0.95 0.99 0.001" solref="0.005 1"/>
    </equality>
    <actuator>
        <general class="panda" name="actuator1" joint="joint1" gainprm="4500" biasprm="0 -4500 -450"/>
        <general class="panda" name="actuator2" joint="joint2" gainprm="4500" biasprm="0 -4500 -450" ctrlrange="-1.7628 1.7628"/>
        <general class="panda" name="actuator3" joint="joint3" gainprm="3500" biasprm="0 -3500 -350"/>
        <general class="panda" name="actuator4" joint="joint4" gainprm="3500" biasprm="0 -3500 -350" ctrlrange="-3.0718 -0.0698"/>
        <general class="panda" name="actuator5" joint="joint5" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12"/>
        <general class="panda" name="actuator6" joint="joint6" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12" ctrlrange="-0.0175 3.7525"/>
        <general class="panda" name="actuator7" joint="joint7" gainprm="2000" biasprm="0 -2000 -200" forcerange="-12 12"/>
        <!-- Remap original ctrlrange (0, 0.04) to (0, 255): 0.04 * 100 / 255 = 0.01568627451 -->
        <general class="panda" name="actuator8" tendon="split" forcerange="-100 100" ctrlrange="0 255" gainprm="0.01568627451 0 0" biasprm="0 -100 -10"/>
    </actuator>
    <keyframe>
        <key name="home" qpos="0 0 0 -1.57079 0 1.57079 -0.7853 0.04 0.04" ctrl="0 0 0 -1.57079 0 1.57079 -0.7853 255"/>
    </keyframe>
</mujoco>
