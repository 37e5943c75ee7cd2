<?xml version="1.0"?>
<!-- tests/data/3rrs_iztech_edited.urdf: robots/3rrs_iztech.urdf edited by hand (tests/design_variation_test.cpp)
     to a = 0.60, b = 0.50, l = 0.75, r = 0.80 m, link sections x1.25, socket frames re-aimed at the home
     pose z = 0.911490 m. The original comment follows.
     The 3-RRS parallel manipulator of the Mechatronics Laboratory, Izmir Institute of Technology
     (Patel et al. 2017, Sec. 2.1 and 4): a = b = 0.550 m, l = 0.700 m, r = 0.775 m.
     Each leg is an open chain; the ball joints are pairs of frames (leg{i}_ball on the passive link,
     platform_socket{i} on the platform) paired by azimuth; the platform is freed by a floating joint
     whose origin is the home pose (alpha = beta = 0, z = 0.9 m). Every joint is zero at home, so a URDF
     viewer shows the robot assembled: the revolute origins are turned by the home angles, and
     theta_i = 33.715 deg + q(leg{i}_active_joint), phi_i - theta_i = 104.989 deg + q(leg{i}_passive_joint)
     (swz reads both offsets from the origins). Limits: theta -40 .. 110 deg (q -73.715 .. 76.285 deg),
     phi - theta -30 .. 150 deg (q -134.989 .. 45.011 deg). (This edit keeps the base's joint origins, so
     its zero is the base's home angles, not its own home.)
     Ball frames: +Z along the passive link (knee to ball); socket frames: +Z along the passive link at
     the home pose (alpha = beta = 0, z = 0.9 m, branch out), so the ball tilt is 0 there; the tilt
     cone (40 deg) is in 3rrs_iztech.srdf. Collision boxes (each <visual> repeats its <collision>) are
     bounding cuboids of the parts; sizes and placement: robots/README.md. -->
<robot name="3rrs_iztech">
  <material name="base_grey"><color rgba="0.45 0.47 0.50 1"/></material>
  <material name="motor_black"><color rgba="0.12 0.12 0.14 1"/></material>
  <material name="active_blue"><color rgba="0.15 0.35 0.75 1"/></material>
  <material name="passive_orange"><color rgba="0.90 0.50 0.10 1"/></material>
  <material name="platform_green"><color rgba="0.20 0.60 0.35 1"/></material>

  <link name="base_link">
    <visual name="leg1_plate">
      <origin xyz="0.315 0.15 -0.195" rpy="0 0 0"/>
      <geometry><box size="0.63 0.6 0.03"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg1_plate">
      <origin xyz="0.315 0.15 -0.195" rpy="0 0 0"/>
      <geometry><box size="0.63 0.6 0.03"/></geometry>
    </collision>
    <visual name="leg1_pedestal">
      <origin xyz="0.5 0.235 -0.13" rpy="0 0 0"/>
      <geometry><box size="0.18 0.37 0.1"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg1_pedestal">
      <origin xyz="0.5 0.235 -0.13" rpy="0 0 0"/>
      <geometry><box size="0.18 0.37 0.1"/></geometry>
    </collision>
    <visual name="leg1_gearbox">
      <origin xyz="0.5 0.125 0.0" rpy="0 0 0"/>
      <geometry><box size="0.16 0.15 0.16"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg1_gearbox">
      <origin xyz="0.5 0.125 0.0" rpy="0 0 0"/>
      <geometry><box size="0.16 0.15 0.16"/></geometry>
    </collision>
    <visual name="leg1_motor">
      <origin xyz="0.5 0.31 0.0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.22 0.14"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg1_motor">
      <origin xyz="0.5 0.31 0.0" rpy="0 0 0"/>
      <geometry><box size="0.14 0.22 0.14"/></geometry>
    </collision>
    <visual name="leg1_bearing">
      <origin xyz="0.5 -0.08 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.12 0.06 0.24"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg1_bearing">
      <origin xyz="0.5 -0.08 -0.06" rpy="0 0 0"/>
      <geometry><box size="0.12 0.06 0.24"/></geometry>
    </collision>
    <visual name="leg2_plate">
      <origin xyz="-0.287403810567666 0.197798002192098 -0.195" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.63 0.6 0.03"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg2_plate">
      <origin xyz="-0.287403810567666 0.197798002192098 -0.195" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.63 0.6 0.03"/></geometry>
    </collision>
    <visual name="leg2_pedestal">
      <origin xyz="-0.453515969889343 0.315512701892219 -0.13" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.18 0.37 0.1"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg2_pedestal">
      <origin xyz="-0.453515969889343 0.315512701892219 -0.13" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.18 0.37 0.1"/></geometry>
    </collision>
    <visual name="leg2_gearbox">
      <origin xyz="-0.358253175473055 0.370512701892219 0.0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.16 0.15 0.16"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg2_gearbox">
      <origin xyz="-0.358253175473055 0.370512701892219 0.0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.16 0.15 0.16"/></geometry>
    </collision>
    <visual name="leg2_motor">
      <origin xyz="-0.518467875173176 0.278012701892219 0.0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.14 0.22 0.14"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg2_motor">
      <origin xyz="-0.518467875173176 0.278012701892219 0.0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.14 0.22 0.14"/></geometry>
    </collision>
    <visual name="leg2_bearing">
      <origin xyz="-0.180717967697245 0.473012701892219 -0.06" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.12 0.06 0.24"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg2_bearing">
      <origin xyz="-0.180717967697245 0.473012701892219 -0.06" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.12 0.06 0.24"/></geometry>
    </collision>
    <visual name="leg3_plate">
      <origin xyz="-0.027596189432334 -0.347798002192098 -0.195" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.63 0.6 0.03"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg3_plate">
      <origin xyz="-0.027596189432334 -0.347798002192098 -0.195" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.63 0.6 0.03"/></geometry>
    </collision>
    <visual name="leg3_pedestal">
      <origin xyz="-0.046484030110657 -0.550512701892219 -0.13" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.18 0.37 0.1"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg3_pedestal">
      <origin xyz="-0.046484030110657 -0.550512701892219 -0.13" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.18 0.37 0.1"/></geometry>
    </collision>
    <visual name="leg3_gearbox">
      <origin xyz="-0.141746824526945 -0.495512701892219 0.0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.16 0.15 0.16"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg3_gearbox">
      <origin xyz="-0.141746824526945 -0.495512701892219 0.0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.16 0.15 0.16"/></geometry>
    </collision>
    <visual name="leg3_motor">
      <origin xyz="0.018467875173176 -0.588012701892219 0.0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.14 0.22 0.14"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg3_motor">
      <origin xyz="0.018467875173176 -0.588012701892219 0.0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.14 0.22 0.14"/></geometry>
    </collision>
    <visual name="leg3_bearing">
      <origin xyz="-0.319282032302755 -0.393012701892219 -0.06" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.12 0.06 0.24"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg3_bearing">
      <origin xyz="-0.319282032302755 -0.393012701892219 -0.06" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.12 0.06 0.24"/></geometry>
    </collision>
  </link>

  <joint name="leg1_active_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg1_active_link"/>
    <origin xyz="0.5 0.0 0.0" rpy="0 -0.5884345237559726 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2865662245537044" upper="1.3314276534377898" effort="400" velocity="1.5"/>
  </joint>
  <link name="leg1_active_link">
    <visual name="leg1_active_bar">
      <origin xyz="0.375 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.878571428571428 0.1 0.1"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg1_active_bar">
      <origin xyz="0.375 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.878571428571428 0.1 0.1"/></geometry>
    </collision>
    <visual name="leg1_active_hub">
      <origin xyz="0.0 -0.0375 0.0" rpy="0 0 0"/>
      <geometry><box size="0.075 0.3 0.0875"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg1_active_hub">
      <origin xyz="0.0 -0.0375 0.0" rpy="0 0 0"/>
      <geometry><box size="0.075 0.3 0.0875"/></geometry>
    </collision>
  </link>
  <joint name="leg1_passive_joint" type="revolute">
    <parent link="leg1_active_link"/>
    <child link="leg1_passive_link"/>
    <origin xyz="0.75 0.0 0.0" rpy="0 -1.8324109305406746 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.3560097061389733" upper="0.7855829474508198" effort="0" velocity="6"/>
  </joint>
  <link name="leg1_passive_link">
    <visual name="leg1_passive_beam">
      <origin xyz="0.389677419354839 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.88258064516129 0.075 0.125"/></geometry>
      <material name="passive_orange"/>
    </visual>
    <collision name="leg1_passive_beam">
      <origin xyz="0.389677419354839 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.88258064516129 0.075 0.125"/></geometry>
    </collision>
  </link>
  <joint name="leg1_ball_joint" type="fixed">
    <parent link="leg1_passive_link"/>
    <child link="leg1_ball"/>
    <origin xyz="0.8 0.0 0.0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="leg1_ball"/>

  <joint name="leg2_active_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg2_active_link"/>
    <origin xyz="-0.25 0.433012701892219 0.0" rpy="0 -0.5884345237559726 2.0943951023931953"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2865662245537044" upper="1.3314276534377898" effort="400" velocity="1.5"/>
  </joint>
  <link name="leg2_active_link">
    <visual name="leg2_active_bar">
      <origin xyz="0.375 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.878571428571428 0.1 0.1"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg2_active_bar">
      <origin xyz="0.375 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.878571428571428 0.1 0.1"/></geometry>
    </collision>
    <visual name="leg2_active_hub">
      <origin xyz="0.0 -0.0375 0.0" rpy="0 0 0"/>
      <geometry><box size="0.075 0.3 0.0875"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg2_active_hub">
      <origin xyz="0.0 -0.0375 0.0" rpy="0 0 0"/>
      <geometry><box size="0.075 0.3 0.0875"/></geometry>
    </collision>
  </link>
  <joint name="leg2_passive_joint" type="revolute">
    <parent link="leg2_active_link"/>
    <child link="leg2_passive_link"/>
    <origin xyz="0.75 0.0 0.0" rpy="0 -1.8324109305406746 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.3560097061389733" upper="0.7855829474508198" effort="0" velocity="6"/>
  </joint>
  <link name="leg2_passive_link">
    <visual name="leg2_passive_beam">
      <origin xyz="0.389677419354839 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.88258064516129 0.075 0.125"/></geometry>
      <material name="passive_orange"/>
    </visual>
    <collision name="leg2_passive_beam">
      <origin xyz="0.389677419354839 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.88258064516129 0.075 0.125"/></geometry>
    </collision>
  </link>
  <joint name="leg2_ball_joint" type="fixed">
    <parent link="leg2_passive_link"/>
    <child link="leg2_ball"/>
    <origin xyz="0.8 0.0 0.0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="leg2_ball"/>

  <joint name="leg3_active_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg3_active_link"/>
    <origin xyz="-0.25 -0.433012701892219 0.0" rpy="0 -0.5884345237559726 4.1887902047863905"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.2865662245537044" upper="1.3314276534377898" effort="400" velocity="1.5"/>
  </joint>
  <link name="leg3_active_link">
    <visual name="leg3_active_bar">
      <origin xyz="0.375 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.878571428571428 0.1 0.1"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg3_active_bar">
      <origin xyz="0.375 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.878571428571428 0.1 0.1"/></geometry>
    </collision>
    <visual name="leg3_active_hub">
      <origin xyz="0.0 -0.0375 0.0" rpy="0 0 0"/>
      <geometry><box size="0.075 0.3 0.0875"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg3_active_hub">
      <origin xyz="0.0 -0.0375 0.0" rpy="0 0 0"/>
      <geometry><box size="0.075 0.3 0.0875"/></geometry>
    </collision>
  </link>
  <joint name="leg3_passive_joint" type="revolute">
    <parent link="leg3_active_link"/>
    <child link="leg3_passive_link"/>
    <origin xyz="0.75 0.0 0.0" rpy="0 -1.8324109305406746 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.3560097061389733" upper="0.7855829474508198" effort="0" velocity="6"/>
  </joint>
  <link name="leg3_passive_link">
    <visual name="leg3_passive_beam">
      <origin xyz="0.389677419354839 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.88258064516129 0.075 0.125"/></geometry>
      <material name="passive_orange"/>
    </visual>
    <collision name="leg3_passive_beam">
      <origin xyz="0.389677419354839 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.88258064516129 0.075 0.125"/></geometry>
    </collision>
  </link>
  <joint name="leg3_ball_joint" type="fixed">
    <parent link="leg3_passive_link"/>
    <child link="leg3_ball"/>
    <origin xyz="0.8 0.0 0.0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="leg3_ball"/>

  <joint name="platform_joint" type="floating">
    <parent link="base_link"/>
    <child link="platform_link"/>
    <origin xyz="0 0 0.9" rpy="0 0 0"/>
  </joint>
  <link name="platform_link">
    <visual name="platform_hub">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.34 0.34 0.04"/></geometry>
      <material name="platform_green"/>
    </visual>
    <collision name="platform_hub">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.34 0.34 0.04"/></geometry>
    </collision>
    <visual name="platform_arm1">
      <origin xyz="0.3 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.6 0.12 0.04"/></geometry>
      <material name="platform_green"/>
    </visual>
    <collision name="platform_arm1">
      <origin xyz="0.3 0.0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.6 0.12 0.04"/></geometry>
    </collision>
    <visual name="platform_arm2">
      <origin xyz="-0.15 0.259807621135332 0.0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.6 0.12 0.04"/></geometry>
      <material name="platform_green"/>
    </visual>
    <collision name="platform_arm2">
      <origin xyz="-0.15 0.259807621135332 0.0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.6 0.12 0.04"/></geometry>
    </collision>
    <visual name="platform_arm3">
      <origin xyz="-0.15 -0.259807621135332 0.0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.6 0.12 0.04"/></geometry>
      <material name="platform_green"/>
    </visual>
    <collision name="platform_arm3">
      <origin xyz="-0.15 -0.259807621135332 0.0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.6 0.12 0.04"/></geometry>
    </collision>
  </link>
  <joint name="platform_socket1_joint" type="fixed">
    <parent link="platform_link"/>
    <child link="platform_socket1"/>
    <origin xyz="0.6 0.0 0.0" rpy="0 -0.7852077761937557 0.0"/>
  </joint>
  <link name="platform_socket1">
    <visual name="platform_socket1_housing">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="platform_socket1_housing">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="platform_socket2_joint" type="fixed">
    <parent link="platform_link"/>
    <child link="platform_socket2"/>
    <origin xyz="-0.3 0.519615242270663 0.0" rpy="0 -0.7852077761937557 2.0943951023931953"/>
  </joint>
  <link name="platform_socket2">
    <visual name="platform_socket2_housing">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="platform_socket2_housing">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <joint name="platform_socket3_joint" type="fixed">
    <parent link="platform_link"/>
    <child link="platform_socket3"/>
    <origin xyz="-0.3 -0.519615242270663 0.0" rpy="0 -0.7852077761937557 4.1887902047863905"/>
  </joint>
  <link name="platform_socket3">
    <visual name="platform_socket3_housing">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="platform_socket3_housing">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
</robot>
