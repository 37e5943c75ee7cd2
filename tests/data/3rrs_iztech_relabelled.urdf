<?xml version="1.0"?>
<!-- Test data: the robot of robots/3rrs_iztech.urdf with the legs labelled differently
     (leg1 at 120 deg, leg2 at 240 deg, leg3 at 0 deg) and other, equivalent joint conventions:
     leg1: active joint frame pitched up by 0.3 rad (theta = 0.3 + q), passive origin pitched back;
     leg2: ball frame reached through two fixed joints in series; socket through two fixed joints;
     leg3: active joint frame flipped (rpy = pi 0 0) with axis 0 1 0, passive joint frame turned
           by pi about z with axis 0 1 0 (phi - theta = -q) and the ball at -0.775 on its x axis. -->
<robot name="3rrs_iztech_relabelled">
  <material name="base_grey"><color rgba="0.45 0.47 0.50 1"/></material>
  <material name="motor_black"><color rgba="0.12 0.12 0.14 1"/></material>
  <material name="active_blue"><color rgba="0.15 0.35 0.75 1"/></material>
  <material name="passive_orange"><color rgba="0.90 0.50 0.10 1"/></material>
  <material name="platform_green"><color rgba="0.20 0.60 0.35 1"/></material>

  <link name="base_link">
    <visual name="leg1_beam">
      <origin xyz="-0.2058012701892219 0.2564582562299426 -0.22" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.65 0.4 0.04"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg1_beam">
      <origin xyz="-0.2058012701892219 0.2564582562299426 -0.22" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.65 0.4 0.04"/></geometry>
    </collision>
    <visual name="leg1_motor">
      <origin xyz="-0.4135640646055101 0.39631397208144137 0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.2 0.2 0.2"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg1_motor">
      <origin xyz="-0.4135640646055101 0.39631397208144137 0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.2 0.2 0.2"/></geometry>
    </collision>
    <visual name="leg1_pedestal">
      <origin xyz="-0.4135640646055101 0.39631397208144137 -0.15" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg1_pedestal">
      <origin xyz="-0.4135640646055101 0.39631397208144137 -0.15" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
    </collision>
    <visual name="leg2_beam">
      <origin xyz="-0.11919872981077823 -0.30645825622994255 -0.22" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.65 0.4 0.04"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg2_beam">
      <origin xyz="-0.11919872981077823 -0.30645825622994255 -0.22" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.65 0.4 0.04"/></geometry>
    </collision>
    <visual name="leg2_motor">
      <origin xyz="-0.1364359353944901 -0.5563139720814412 0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.2 0.2 0.2"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg2_motor">
      <origin xyz="-0.1364359353944901 -0.5563139720814412 0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.2 0.2 0.2"/></geometry>
    </collision>
    <visual name="leg2_pedestal">
      <origin xyz="-0.1364359353944901 -0.5563139720814412 -0.15" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg2_pedestal">
      <origin xyz="-0.1364359353944901 -0.5563139720814412 -0.15" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
    </collision>
    <visual name="leg3_beam">
      <origin xyz="0.325 0.05 -0.22" rpy="0 0 0"/>
      <geometry><box size="0.65 0.4 0.04"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg3_beam">
      <origin xyz="0.325 0.05 -0.22" rpy="0 0 0"/>
      <geometry><box size="0.65 0.4 0.04"/></geometry>
    </collision>
    <visual name="leg3_motor">
      <origin xyz="0.55 0.16 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.2"/></geometry>
      <material name="motor_black"/>
    </visual>
    <collision name="leg3_motor">
      <origin xyz="0.55 0.16 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.2"/></geometry>
    </collision>
    <visual name="leg3_pedestal">
      <origin xyz="0.55 0.16 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision name="leg3_pedestal">
      <origin xyz="0.55 0.16 -0.15" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.1"/></geometry>
    </collision>
  </link>

  <joint name="leg1_active_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg1_active_link"/>
    <origin xyz="-0.275 0.47631397208144133 0" rpy="0 -0.3 2.0943951023931953"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.8236" upper="2.318" effort="400" velocity="1.5"/>
  </joint>
  <link name="leg1_active_link">
    <visual name="leg1_active_bar">
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <geometry><box size="0.76 0.06 0.06"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg1_active_bar">
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <geometry><box size="0.76 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="leg1_passive_joint" type="revolute">
    <parent link="leg1_active_link"/>
    <child link="leg1_passive_link"/>
    <origin xyz="0.7 0 0" rpy="0 0.3 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.318" upper="2.918" effort="0" velocity="6"/>
  </joint>
  <link name="leg1_passive_link">
    <visual name="leg1_passive_beam">
      <origin xyz="0.3875 0 0" rpy="0 0 0"/>
      <geometry><box size="0.775 0.05 0.08"/></geometry>
      <material name="passive_orange"/>
    </visual>
    <collision name="leg1_passive_beam">
      <origin xyz="0.3875 0 0" rpy="0 0 0"/>
      <geometry><box size="0.775 0.05 0.08"/></geometry>
    </collision>
  </link>
  <joint name="leg1_ball_joint" type="fixed">
    <parent link="leg1_passive_link"/>
    <child link="leg1_ball"/>
    <origin xyz="0.775 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leg1_ball"/>

  <joint name="leg2_active_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg2_active_link"/>
    <origin xyz="-0.275 -0.47631397208144116 0" rpy="0 0 4.1887902047863905"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.5236" upper="2.618" effort="400" velocity="1.5"/>
  </joint>
  <link name="leg2_active_link">
    <visual name="leg2_active_bar">
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <geometry><box size="0.76 0.06 0.06"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg2_active_bar">
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <geometry><box size="0.76 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="leg2_passive_joint" type="revolute">
    <parent link="leg2_active_link"/>
    <child link="leg2_passive_link"/>
    <origin xyz="0.7 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.618" upper="2.618" effort="0" velocity="6"/>
  </joint>
  <link name="leg2_passive_link">
    <visual name="leg2_passive_beam">
      <origin xyz="0.3875 0 0" rpy="0 0 0"/>
      <geometry><box size="0.775 0.05 0.08"/></geometry>
      <material name="passive_orange"/>
    </visual>
    <collision name="leg2_passive_beam">
      <origin xyz="0.3875 0 0" rpy="0 0 0"/>
      <geometry><box size="0.775 0.05 0.08"/></geometry>
    </collision>
  </link>
  <joint name="leg2_ball_mount_joint" type="fixed">
    <parent link="leg2_passive_link"/>
    <child link="leg2_ball_mount"/>
    <origin xyz="0.4 0 0" rpy="0.2 0 0"/>
  </joint>
  <link name="leg2_ball_mount"/>
  <joint name="leg2_ball_joint" type="fixed">
    <parent link="leg2_ball_mount"/>
    <child link="leg2_ball"/>
    <origin xyz="0.375 0 0" rpy="-0.2 0 0"/>
  </joint>
  <link name="leg2_ball"/>

  <joint name="leg3_active_joint" type="revolute">
    <parent link="base_link"/>
    <child link="leg3_active_link"/>
    <origin xyz="0.55 0 0" rpy="3.141592653589793 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="2.618" effort="400" velocity="1.5"/>
  </joint>
  <link name="leg3_active_link">
    <visual name="leg3_active_bar">
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <geometry><box size="0.76 0.06 0.06"/></geometry>
      <material name="active_blue"/>
    </visual>
    <collision name="leg3_active_bar">
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <geometry><box size="0.76 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="leg3_passive_joint" type="revolute">
    <parent link="leg3_active_link"/>
    <child link="leg3_passive_link"/>
    <origin xyz="0.7 0 0" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.618" upper="2.618" effort="0" velocity="6"/>
  </joint>
  <link name="leg3_passive_link">
    <visual name="leg3_passive_beam">
      <origin xyz="-0.3875 0 0" rpy="0 0 0"/>
      <geometry><box size="0.775 0.05 0.08"/></geometry>
      <material name="passive_orange"/>
    </visual>
    <collision name="leg3_passive_beam">
      <origin xyz="-0.3875 0 0" rpy="0 0 0"/>
      <geometry><box size="0.775 0.05 0.08"/></geometry>
    </collision>
  </link>
  <joint name="leg3_ball_joint" type="fixed">
    <parent link="leg3_passive_link"/>
    <child link="leg3_ball"/>
    <origin xyz="-0.775 0 0" rpy="0 0 0"/>
  </joint>
  <link name="leg3_ball"/>

  <joint name="platform_joint" type="floating">
    <parent link="base_link"/>
    <child link="platform_link"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>
  </joint>
  <link name="platform_link">
    <visual name="platform_hub">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.03"/></geometry>
      <material name="platform_green"/>
    </visual>
    <collision name="platform_hub">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.03"/></geometry>
    </collision>
    <visual name="platform_arm1">
      <origin xyz="-0.11 0.1905255888325765 0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.44 0.1 0.03"/></geometry>
      <material name="platform_green"/>
    </visual>
    <collision name="platform_arm1">
      <origin xyz="-0.11 0.1905255888325765 0" rpy="0 0 2.0943951023931953"/>
      <geometry><box size="0.44 0.1 0.03"/></geometry>
    </collision>
    <visual name="platform_arm2">
      <origin xyz="-0.11 -0.19052558883257645 0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.44 0.1 0.03"/></geometry>
      <material name="platform_green"/>
    </visual>
    <collision name="platform_arm2">
      <origin xyz="-0.11 -0.19052558883257645 0" rpy="0 0 4.1887902047863905"/>
      <geometry><box size="0.44 0.1 0.03"/></geometry>
    </collision>
    <visual name="platform_arm3">
      <origin xyz="0.22 0 0" rpy="0 0 0"/>
      <geometry><box size="0.44 0.1 0.03"/></geometry>
      <material name="platform_green"/>
    </visual>
    <collision name="platform_arm3">
      <origin xyz="0.22 0 0" rpy="0 0 0"/>
      <geometry><box size="0.44 0.1 0.03"/></geometry>
    </collision>
  </link>
  <joint name="platform_socket1_joint" type="fixed">
    <parent link="platform_link"/>
    <child link="platform_socket1"/>
    <origin xyz="-0.275 0.47631397208144133 0" rpy="0 0 2.0943951023931953"/>
  </joint>
  <link name="platform_socket1"/>
  <joint name="platform_socket2_mount_joint" type="fixed">
    <parent link="platform_link"/>
    <child link="platform_socket2_mount"/>
    <origin xyz="0 0 0.1" rpy="0 0 4.1887902047863905"/>
  </joint>
  <link name="platform_socket2_mount"/>
  <joint name="platform_socket2_joint" type="fixed">
    <parent link="platform_socket2_mount"/>
    <child link="platform_socket2"/>
    <origin xyz="0.55 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="platform_socket2"/>
  <joint name="platform_socket3_joint" type="fixed">
    <parent link="platform_link"/>
    <child link="platform_socket3"/>
    <origin xyz="0.55 0 0" rpy="0 0 0"/>
  </joint>
  <link name="platform_socket3"/>
</robot>
