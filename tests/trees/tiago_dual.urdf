<?xml version="1.0"?>
<!--
  Copyright (c) 2019, PAL Robotics, S.L.
  All rights reserved.

  This work is licensed under the Creative Commons Attribution-NonCommercial-NoDerivs 3.0 Unported License.
  To view a copy of this license, visit http://creativecommons.org/licenses/by-nc-nd/3.0/ or send a letter to
  Creative Commons, 444 Castro Street, Suite 900, Mountain View, California, 94041, USA.
-->
<!-- tiago_dual.urdf: see tests/trees/SOURCES.md (visual, collision, gazebo and transmission elements stripped) -->
<robot name="tiago_dual">
  <material name="Hey5DarkGrey">
    <color rgba="0.1 0.1 0.1 1.0" />
  </material>
  <material name="FlatBlack">
    <color rgba="0.1 0.1 0.1 1" />
  </material>
  <material name="Black">
    <color rgba="0 0 0 1" />
  </material>
  <material name="Orange">
    <color rgba="1 0.5088 0.0468 1" />
  </material>
  <material name="Blue">
    <color rgba="0.0 0.0 0.8 1.0" />
  </material>
  <material name="Green">
    <color rgba="0.0 0.8 0.0 1.0" />
  </material>
  <material name="Grey">
    <color rgba="0.7 0.7 0.7 1.0" />
  </material>
  <material name="LightGrey">
    <color rgba="0.9 0.9 0.9 1.0" />
  </material>
  <material name="DarkGrey">
    <color rgba="0.1 0.1 0.1 1.0" />
  </material>
  <material name="Red">
    <color rgba="0.8 0.0 0.0 1.0" />
  </material>
  <material name="White">
    <color rgba="1.0 1.0 1.0 1.0" />
  </material>
  <material name="Yellow">
    <color rgba="0.96 0.88 0.14 1.0" />
  </material>
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00000106 0.00000109 0.0000387" />
      <mass value="28.26649" />
      <inertia ixx="0.465408937" ixy="0.002160024" ixz="-0.001760255" iyy="0.483193291" iyz="-0.000655952" izz="0.550939703" />
    </inertial>
  </link>
  <link name="base_footprint">
    <inertial>
      <mass value="0.0" />
      <origin xyz="0.0 0.0 0.0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.0985" />
    <child link="base_link" />
    <parent link="base_footprint" />
  </joint>
  <link name="base_cover_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.22414000000 0.00002000000 0.04681000000" />
      <mass value="0.25821000000" />
      <inertia ixx="0.00023719188" ixy="0.00000006119" ixz="-0.00000011799" iyy="0.00028335052" iyz="0.00000000774" izz="0.00038497063" />
    </inertial>
  </link>
  <joint name="cover_joint" type="fixed">
    <parent link="base_footprint" />
    <child link="base_cover_link" />
    <origin rpy="0 0 0" xyz="0 0 0.13" />
  </joint>
  <link name="base_antenna_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.000001" />
      <inertia ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849" />
    </inertial>
  </link>
  <joint name="base_antenna_left_joint" type="fixed">
    <parent link="base_link" />
    <child link="base_antenna_left_link" />
    <origin rpy="0 0 0" xyz="-0.201 0.1062 0.195" />
  </joint>
  <link name="base_antenna_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.000001" />
      <inertia ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849" />
    </inertial>
  </link>
  <joint name="base_antenna_right_joint" type="fixed">
    <parent link="base_link" />
    <child link="base_antenna_right_link" />
    <origin rpy="0 0 0" xyz="-0.201 -0.1062 0.195" />
  </joint>
  <link name="base_imu_link">
    <inertial>
      <mass value="0.01" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.000001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000001" />
    </inertial>
  </link>
  <joint name="base_imu_joint" type="fixed">
    <parent link="base_link" />
    <child link="base_imu_link" />
    <origin rpy="0 0 -1.5707963267948966" xyz="0.10171 0 0.11282" />
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 -0.00207" />
      <mass value="1.82362" />
      <inertia ixx="0.00499743171" ixy="4.464e-08" ixz="-0.00000002245" iyy="0.00499741733" iyz="-1.64e-09" izz="0.00839239692" />
    </inertial>
  </link>
  <link name="suspension_right_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 -0.02" />
      <mass value="10" />
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.0" />
    </inertial>
    <kinematic>0</kinematic>
    <gravity>1</gravity>
  </link>
  <joint name="suspension_right_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="100.0" lower="-0.005" upper="0.005" velocity="1.0" />
    <child link="suspension_right_link" />
    <parent link="base_link" />
    <calibration rising="0.0" />
    <dynamics damping="100" />
    <safety_controller k_position="0" k_velocity="10" soft_lower_limit="-0.005" soft_upper_limit="0.005" />
  </joint>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="suspension_right_link" />
    <child link="wheel_right_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="0 -0.2022 0.0" />
    <axis xyz="0 0 1" />
    <limit effort="6.0" velocity="10.152284263959391" />
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.00207" />
      <mass value="1.82362" />
      <inertia ixx="0.00499743171" ixy="-4.464e-08" ixz="-0.00000002245" iyy="0.00499741733" iyz="1.64e-09" izz="0.00839239692" />
    </inertial>
  </link>
  <link name="suspension_left_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 -0.02" />
      <mass value="10" />
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.0" />
    </inertial>
    <kinematic>0</kinematic>
    <gravity>1</gravity>
  </link>
  <joint name="suspension_left_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="100.0" lower="-0.005" upper="0.005" velocity="1.0" />
    <child link="suspension_left_link" />
    <parent link="base_link" />
    <calibration rising="0.0" />
    <dynamics damping="100" />
    <safety_controller k_position="0" k_velocity="10" soft_lower_limit="-0.005" soft_upper_limit="0.005" />
  </joint>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="suspension_left_link" />
    <child link="wheel_left_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0.2022 0.0" />
    <axis xyz="0 0 1" />
    <limit effort="6.0" velocity="10.152284263959391" />
  </joint>
  <link name="caster_front_right_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00634599 0.00005347 -0.02037519" />
      <mass value="0.05144761" />
      <inertia ixx="0.00001513" ixy="-0.00000003" ixz="0.00000267" iyy="0.00001309" iyz="-0.00000005" izz="0.00001198" />
    </inertial>
  </link>
  <link name="caster_front_right_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.08855784" />
      <inertia ixx="0.00001075" ixy="0" ixz="0" iyy="0.00001541" iyz="0" izz="0.00001075" />
    </inertial>
  </link>
  <joint name="caster_front_right_1_joint" type="continuous">
    <parent link="base_link" />
    <child link="caster_front_right_1_link" />
    <origin rpy="0 0 0" xyz="0.1695 -0.102 -0.0335" />
    <axis xyz="0 0 1" />
    <dynamics damping="0.005" friction="0.0" />
  </joint>
  <joint name="caster_front_right_2_joint" type="continuous">
    <parent link="caster_front_right_1_link" />
    <child link="caster_front_right_2_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.016 0.0000 -0.040" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="caster_front_left_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00634599 0.00005347 -0.02037519" />
      <mass value="0.05144761" />
      <inertia ixx="0.00001513" ixy="-0.00000003" ixz="0.00000267" iyy="0.00001309" iyz="-0.00000005" izz="0.00001198" />
    </inertial>
  </link>
  <link name="caster_front_left_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.08855784" />
      <inertia ixx="0.00001075" ixy="0" ixz="0" iyy="0.00001541" iyz="0" izz="0.00001075" />
    </inertial>
  </link>
  <joint name="caster_front_left_1_joint" type="continuous">
    <parent link="base_link" />
    <child link="caster_front_left_1_link" />
    <origin rpy="0 0 0" xyz="0.1695 0.102 -0.0335" />
    <axis xyz="0 0 1" />
    <dynamics damping="0.005" friction="0.0" />
  </joint>
  <joint name="caster_front_left_2_joint" type="continuous">
    <parent link="caster_front_left_1_link" />
    <child link="caster_front_left_2_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.016 0.0000 -0.040" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="caster_back_right_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00634599 0.00005347 -0.02037519" />
      <mass value="0.05144761" />
      <inertia ixx="0.00001513" ixy="-0.00000003" ixz="0.00000267" iyy="0.00001309" iyz="-0.00000005" izz="0.00001198" />
    </inertial>
  </link>
  <link name="caster_back_right_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.08855784" />
      <inertia ixx="0.00001075" ixy="0" ixz="0" iyy="0.00001541" iyz="0" izz="0.00001075" />
    </inertial>
  </link>
  <joint name="caster_back_right_1_joint" type="continuous">
    <parent link="base_link" />
    <child link="caster_back_right_1_link" />
    <origin rpy="0 0 0" xyz="-0.17350000000000002 -0.102 -0.0335" />
    <axis xyz="0 0 1" />
    <dynamics damping="0.005" friction="0.0" />
  </joint>
  <joint name="caster_back_right_2_joint" type="continuous">
    <parent link="caster_back_right_1_link" />
    <child link="caster_back_right_2_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.016 0.0000 -0.040" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="caster_back_left_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00634599 0.00005347 -0.02037519" />
      <mass value="0.05144761" />
      <inertia ixx="0.00001513" ixy="-0.00000003" ixz="0.00000267" iyy="0.00001309" iyz="-0.00000005" izz="0.00001198" />
    </inertial>
  </link>
  <link name="caster_back_left_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.08855784" />
      <inertia ixx="0.00001075" ixy="0" ixz="0" iyy="0.00001541" iyz="0" izz="0.00001075" />
    </inertial>
  </link>
  <joint name="caster_back_left_1_joint" type="continuous">
    <parent link="base_link" />
    <child link="caster_back_left_1_link" />
    <origin rpy="0 0 0" xyz="-0.17350000000000002 0.102 -0.0335" />
    <axis xyz="0 0 1" />
    <dynamics damping="0.005" friction="0.0" />
  </joint>
  <joint name="caster_back_left_2_joint" type="continuous">
    <parent link="caster_back_left_1_link" />
    <child link="caster_back_left_2_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.016 0.0000 -0.040" />
    <axis xyz="0 0 1" />
  </joint>
  <link name="torso_fixed_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.02435 -0.00464 0.15900" />
      <mass value="14.01360" />
      <inertia ixx="0.38341100000" ixy="0.00036400000" ixz="-0.02438900000" iyy="0.40577300000" iyz="-0.00078200000" izz="0.07699800000" />
    </inertial>
  </link>
  <joint name="torso_fixed_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.062 0.0 0.193" />
    <parent link="base_link" />
    <child link="torso_fixed_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="torso_fixed_column_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.000001" ixy="0" ixz="0" iyy="0.000001" iyz="0" izz="0.000001" />
    </inertial>
  </link>
  <joint name="torso_fixed_column_joint" type="fixed">
    <origin rpy="0 0 0" xyz="-0.062 0 0.195" />
    <parent link="base_link" />
    <child link="torso_fixed_column_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.04361 -0.00116 -0.17334" />
      <mass value="9.594213" />
      <inertia ixx="0.326395" ixy="-0.000844" ixz="-0.018905" iyy="0.235332" iyz="0.009042" izz="0.176168" />
    </inertial>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.597" />
    <parent link="torso_fixed_link" />
    <child link="torso_lift_link" />
    <axis xyz="0 0 1" />
    <limit effort="2000" lower="0" upper="0.35" velocity="0.07" />
    <calibration rising="0.0" />
    <dynamics damping="1000" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="0.0" soft_upper_limit="0.35" />
  </joint>
  <link name="head_1_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.00508 0.00237 0.07229" />
      <mass value="0.62220" />
      <inertia ixx="0.00119200000" ixy="-0.00000700000" ixz="0.00009600000" iyy="0.00140200000" iyz="0.00000400000" izz="0.00088900000" />
    </inertial>
  </link>
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link" />
    <child link="head_1_link" />
    <origin rpy="0 0 0" xyz="0.182 0.0 0.0" />
    <axis xyz="0 0 1" />
    <limit effort="5.197" lower="-1.3089969389957472" upper="1.3089969389957472" velocity="3.0" />
    <dynamics damping="0.5" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-1.2389969389957471" soft_upper_limit="1.2389969389957471" />
  </joint>
  <link name="head_2_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.04700 0.05542 0.00022" />
      <mass value="0.66123" />
      <inertia ixx="0.00462000000" ixy="0.00068900000" ixz="0.00000600000" iyy="0.00486100000" iyz="0.00000600000" izz="0.00313200000" />
    </inertial>
  </link>
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link" />
    <child link="head_2_link" />
    <origin rpy="1.5707963267948966 0 0" xyz="0.005 0.0 0.098" />
    <axis xyz="0 0 1" />
    <limit effort="2.77" lower="-1.0471975511965976" upper="0.7853981633974483" velocity="3.0" />
    <dynamics damping="0.5" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-0.9771975511965976" soft_upper_limit="0.7153981633974482" />
  </joint>
  <joint name="xtion_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 0.0" xyz="0.0908 0.08 0.0" />
    <parent link="head_2_link" />
    <child link="xtion_link" />
  </joint>
  <link name="xtion_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00936000000 -0.00003000000 -0.00273000000" />
      <mass value="0.21970000000" />
      <inertia ixx="0.00000429247" ixy="0.00000000000" ixz="0.00000002565" iyy="0.00000008027" iyz="0.00000000000" izz="0.00000427339" />
    </inertial>
  </link>
  <joint name="xtion_optical_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="xtion_link" />
    <child link="xtion_optical_frame" />
  </joint>
  <link name="xtion_optical_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="xtion_depth_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.047 0.0" />
    <parent link="xtion_link" />
    <child link="xtion_depth_frame" />
  </joint>
  <link name="xtion_depth_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="xtion_depth_optical_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="xtion_depth_frame" />
    <child link="xtion_depth_optical_frame" />
  </joint>
  <link name="xtion_depth_optical_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="xtion_rgb_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.022 0.0" />
    <parent link="xtion_link" />
    <child link="xtion_rgb_frame" />
  </joint>
  <link name="xtion_rgb_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="xtion_rgb_optical_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="xtion_rgb_frame" />
    <child link="xtion_rgb_optical_frame" />
  </joint>
  <link name="xtion_rgb_optical_frame">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.001" />
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001" />
    </inertial>
  </link>
  <link name="arm_left_1_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.061191 -0.022397 0.012835" />
      <mass value="1.563428" />
      <inertia ixx="0.002529557200534" ixy="0.001772658202902" ixz="-0.001160802456787" iyy="0.006151528952273" iyz="-0.000425117467205" izz="0.006706206496406" />
    </inertial>
  </link>
  <joint name="arm_left_1_joint" type="revolute">
    <parent link="torso_lift_link" />
    <child link="arm_left_1_link" />
    <origin rpy="3.141592653589793 0 1.5707963267948966" xyz="0.02556 0.19 -0.171" />
    <axis xyz="0 0 1" />
    <limit effort="43.0" lower="-1.1780972450961724" upper="1.5707963267948966" velocity="1.95" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-1.1080972450961724" soft_upper_limit="1.5007963267948965" />
  </joint>
  <link name="arm_left_2_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.030432 0.000229 0.005942" />
      <mass value="1.800397" />
      <inertia ixx="0.001809" ixy="-1.5e-05" ixz="-0.000254" iyy="0.004333" iyz="-1.4e-05" izz="0.004341" />
    </inertial>
  </link>
  <joint name="arm_left_2_joint" type="revolute">
    <parent link="arm_left_1_link" />
    <child link="arm_left_2_link" />
    <origin rpy="1.5707963267948966 0.0 0.0" xyz="0.125 -0.0195 0.031" />
    <axis xyz="0 0 1" />
    <limit effort="43.0" lower="-1.1780972450961724" upper="1.5707963267948966" velocity="1.95" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-1.1080972450961724" soft_upper_limit="1.5007963267948965" />
  </joint>
  <link name="arm_left_3_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.007418 -0.004361 0.134194" />
      <mass value="1.8" />
      <inertia ixx="0.019541" ixy="-0.000105" ixz="-0.001717" iyy="0.019936" iyz="-0.000852" izz="0.002864" />
    </inertial>
  </link>
  <joint name="arm_left_3_joint" type="revolute">
    <parent link="arm_left_2_link" />
    <child link="arm_left_3_link" />
    <origin rpy="-1.5707963267948966 3.141592653589793 -1.5707963267948966" xyz="0.0895 0.0 -0.0015" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-0.7853981633974483" upper="3.9269908169872414" velocity="2.35" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-0.7153981633974482" soft_upper_limit="3.8569908169872416" />
  </joint>
  <link name="arm_left_4_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.095658 -0.014666 -0.018133" />
      <mass value="1.432697" />
      <inertia ixx="0.002040" ixy="-0.000725" ixz="0.00115" iyy="0.008424" iyz="-0.000204" izz="0.008686" />
    </inertial>
  </link>
  <joint name="arm_left_4_joint" type="revolute">
    <parent link="arm_left_3_link" />
    <child link="arm_left_4_link" />
    <origin rpy="1.5707963267948966 -1.5707963267948966 0.0" xyz="-0.02 -0.027 0.222" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-0.39269908169872414" upper="2.356194490192345" velocity="2.35" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-0.32269908169872413" soft_upper_limit="2.286194490192345" />
  </joint>
  <link name="arm_left_5_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.001078 -0.000151 0.077173" />
      <mass value="1.655819" />
      <inertia ixx="0.00613800000" ixy="-0.00000400000" ixz="0.00015600000" iyy="0.00564000000" iyz="0.00002200000" izz="0.00179700000" />
    </inertial>
  </link>
  <joint name="arm_left_5_joint" type="revolute">
    <parent link="arm_left_4_link" />
    <child link="arm_left_5_link" />
    <origin rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966" xyz="0.162 -0.02 -0.027" />
    <axis xyz="0 0 1" />
    <limit effort="3" lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.95" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-2.0743951023931952" soft_upper_limit="2.0743951023931952" />
  </joint>
  <link name="arm_left_6_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.000153 -0.003122 0.000183" />
      <mass value="0.370063" />
      <inertia ixx="0.00021500000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00017000000" iyz="0.00000200000" izz="0.00017400000" />
    </inertial>
  </link>
  <joint name="arm_left_6_joint" type="revolute">
    <parent link="arm_left_5_link" />
    <child link="arm_left_6_link" />
    <origin rpy="0.0 -1.5707963267948966 -1.5707963267948966" xyz="0 0 -0.15" />
    <axis xyz="0 0 1" />
    <limit effort="6.6" lower="-1.413716694115407" upper="1.413716694115407" velocity="1.76" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-1.3937166941154069" soft_upper_limit="1.3937166941154069" />
  </joint>
  <link name="arm_left_7_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.000010 -0.000003 -0.007774" />
      <mass value="0.234252" />
      <inertia ixx="0.00014200000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00011300000" iyz="0.00000000000" izz="0.00005200000" />
    </inertial>
  </link>
  <joint name="arm_left_7_joint" type="revolute">
    <parent link="arm_left_6_link" />
    <child link="arm_left_7_link" />
    <origin rpy="1.5707963267948966 0.0 1.5707963267948966" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="6.6" lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.76" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-2.0743951023931952" soft_upper_limit="2.0743951023931952" />
  </joint>
  <link name="arm_left_tool_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="arm_left_tool_joint" type="fixed">
    <parent link="arm_left_7_link" />
    <child link="arm_left_tool_link" />
    <origin rpy="1.5707963267948966 1.5707963267948966 3.141592653589793" xyz="0 0 -0.046" />
  </joint>
  <link name="wrist_left_ft_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="wrist_left_ft_joint" type="fixed">
    <parent link="arm_left_tool_link" />
    <child link="wrist_left_ft_link" />
    <origin rpy="1.5707963267948966 0 1.5707963267948966" xyz="0.00785 0 0" />
  </joint>
  <link name="wrist_left_ft_tool_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="wrist_left_tool_joint" type="fixed">
    <parent link="wrist_left_ft_link" />
    <child link="wrist_left_ft_tool_link" />
    <origin rpy="-1.5707963267948966 -1.5707963267948966 0" xyz="0 0 0.012725" />
  </joint>
  <link name="hand_left_tool_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0001" />
      <inertia ixx="0.00001" ixy="0.0" ixz="0.0" iyy="0.00001" iyz="0.0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="hand_left_tool_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="wrist_left_ft_tool_link" />
    <child link="hand_left_tool_link" />
    <axis xyz="0 0 0" />
  </joint>
  <joint name="hand_left_palm_joint" type="fixed">
    <parent link="wrist_left_ft_tool_link" />
    <child link="hand_left_palm_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <link name="hand_left_palm_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0641 -0.0022 0.0021" />
      <mass value="0.4" />
      <inertia ixx="0.000305100" ixy="0.000005037" ixz="0.000015302" iyy="0.000811920" iyz="0.000007622" izz="0.000655851" />
    </inertial>
  </link>
  <joint name="hand_left_thumb_joint" type="revolute">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_thumb_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-2.6179938779914944" upper="6.283185307179586" velocity="3.35" />
    <dynamics damping="0.5" friction="0.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-2.6179938779914944" soft_upper_limit="6.283185307179586" />
  </joint>
  <link name="hand_left_thumb_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_index_joint" type="revolute">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_index_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-3.0543261909900767" upper="6.806784082777885" velocity="3.35" />
    <dynamics damping="0.5" friction="0.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-3.0543261909900767" soft_upper_limit="6.806784082777885" />
  </joint>
  <link name="hand_left_index_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_mrl_joint" type="revolute">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_mrl_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-2.530727415391778" upper="9.250245035569947" velocity="3.56" />
    <dynamics damping="0.5" friction="0.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-2.530727415391778" soft_upper_limit="9.250245035569947" />
  </joint>
  <link name="hand_left_mrl_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_thumb_abd_joint" type="revolute">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_thumb_abd_link" />
    <origin rpy="0 1.1344640137963142 0" xyz="0.0901 0.0134 -0.038" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="1.5707963267948966" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_thumb_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0132 0.0037 -0.0017" />
      <mass value="0.014" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_thumb_virtual_1_joint" type="revolute">
    <parent link="hand_left_thumb_abd_link" />
    <child link="hand_left_thumb_virtual_1_link" />
    <origin rpy="1.1442378576074825 0 0" xyz="0.0225 0.003 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_thumb_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_thumb_flex_1_joint" type="revolute">
    <parent link="hand_left_thumb_virtual_1_link" />
    <child link="hand_left_thumb_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_thumb_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_thumb_virtual_2_joint" type="revolute">
    <parent link="hand_left_thumb_flex_1_link" />
    <child link="hand_left_thumb_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_thumb_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_thumb_flex_2_joint" type="revolute">
    <parent link="hand_left_thumb_virtual_2_link" />
    <child link="hand_left_thumb_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_thumb_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_index_abd_joint" type="revolute">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_index_abd_link" />
    <origin rpy="1.5707963267948966 0.5235987755982988 0" xyz="0.1265 0.0042 -0.0265" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_index_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_index_virtual_1_joint" type="revolute">
    <parent link="hand_left_index_abd_link" />
    <child link="hand_left_index_virtual_1_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_index_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_index_flex_1_joint" type="revolute">
    <parent link="hand_left_index_virtual_1_link" />
    <child link="hand_left_index_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_index_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_index_virtual_2_joint" type="revolute">
    <parent link="hand_left_index_flex_1_link" />
    <child link="hand_left_index_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_index_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_index_flex_2_joint" type="revolute">
    <parent link="hand_left_index_virtual_2_link" />
    <child link="hand_left_index_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_index_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_index_virtual_3_joint" type="revolute">
    <parent link="hand_left_index_flex_2_link" />
    <child link="hand_left_index_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_index_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_index_flex_3_joint" type="revolute">
    <parent link="hand_left_index_virtual_3_link" />
    <child link="hand_left_index_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_index_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_middle_abd_joint" type="revolute">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_middle_abd_link" />
    <origin rpy="1.5707963267948966 0 0" xyz="0.1335 0.0042 -0.007" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_middle_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_middle_virtual_1_joint" type="revolute">
    <parent link="hand_left_middle_abd_link" />
    <child link="hand_left_middle_virtual_1_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_middle_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_middle_flex_1_joint" type="revolute">
    <parent link="hand_left_middle_virtual_1_link" />
    <child link="hand_left_middle_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_middle_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_middle_virtual_2_joint" type="revolute">
    <parent link="hand_left_middle_flex_1_link" />
    <child link="hand_left_middle_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_middle_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_middle_flex_2_joint" type="revolute">
    <parent link="hand_left_middle_virtual_2_link" />
    <child link="hand_left_middle_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_middle_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_middle_virtual_3_joint" type="revolute">
    <parent link="hand_left_middle_flex_2_link" />
    <child link="hand_left_middle_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_middle_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_middle_flex_3_joint" type="revolute">
    <parent link="hand_left_middle_virtual_3_link" />
    <child link="hand_left_middle_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_middle_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_ring_abd_joint" type="revolute">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_ring_abd_link" />
    <origin rpy="1.5707963267948966 -0.2617993877991494 0" xyz="0.1265 0.0042 0.0125" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_ring_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_ring_virtual_1_joint" type="revolute">
    <parent link="hand_left_ring_abd_link" />
    <child link="hand_left_ring_virtual_1_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_ring_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_ring_flex_1_joint" type="revolute">
    <parent link="hand_left_ring_virtual_1_link" />
    <child link="hand_left_ring_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_ring_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_ring_virtual_2_joint" type="revolute">
    <parent link="hand_left_ring_flex_1_link" />
    <child link="hand_left_ring_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_ring_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_ring_flex_2_joint" type="revolute">
    <parent link="hand_left_ring_virtual_2_link" />
    <child link="hand_left_ring_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_ring_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_ring_virtual_3_joint" type="revolute">
    <parent link="hand_left_ring_flex_2_link" />
    <child link="hand_left_ring_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_ring_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_ring_flex_3_joint" type="revolute">
    <parent link="hand_left_ring_virtual_3_link" />
    <child link="hand_left_ring_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_ring_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_little_abd_joint" type="revolute">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_little_abd_link" />
    <origin rpy="1.5707963267948966 -0.5235987755982988 0" xyz="0.1165 0.0042 0.032" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_little_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_little_virtual_1_joint" type="revolute">
    <parent link="hand_left_little_abd_link" />
    <child link="hand_left_little_virtual_1_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_little_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_little_flex_1_joint" type="revolute">
    <parent link="hand_left_little_virtual_1_link" />
    <child link="hand_left_little_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_little_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_little_virtual_2_joint" type="revolute">
    <parent link="hand_left_little_flex_1_link" />
    <child link="hand_left_little_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_little_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_little_flex_2_joint" type="revolute">
    <parent link="hand_left_little_virtual_2_link" />
    <child link="hand_left_little_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_little_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_little_virtual_3_joint" type="revolute">
    <parent link="hand_left_little_flex_2_link" />
    <child link="hand_left_little_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_little_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_left_little_flex_3_joint" type="revolute">
    <parent link="hand_left_little_virtual_3_link" />
    <child link="hand_left_little_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_left_little_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <link name="hand_left_grasping_frame">
    <inertial>
      <mass value="0.0" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0" izz="0.0" />
    </inertial>
  </link>
  <joint name="hand_left_grasping_fixed_joint" type="fixed">
    <parent link="hand_left_palm_link" />
    <child link="hand_left_grasping_frame" />
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.13 0.02 0" />
  </joint>
  <joint name="hand_left_safety_box_joint" type="fixed">
    <parent link="wrist_left_ft_tool_link" />
    <child link="hand_left_safety_box" />
    <origin rpy="0 0 0" xyz="0.1 0.02 -0.02" />
  </joint>
  <link name="hand_left_safety_box">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0001" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
  <link name="arm_right_1_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.061191 -0.022397 -0.012835" />
      <mass value="1.563428" />
      <inertia ixx="0.002529557200534" ixy="-0.001772658202902" ixz="-0.001160802456787" iyy="0.006151528952273" iyz="0.000425117467205" izz="0.006706206496406" />
    </inertial>
  </link>
  <joint name="arm_right_1_joint" type="revolute">
    <parent link="torso_lift_link" />
    <child link="arm_right_1_link" />
    <origin rpy="0 0 -1.5707963267948966" xyz="0.02556 -0.19 -0.171" />
    <axis xyz="0 0 1" />
    <limit effort="43.0" lower="-1.1780972450961724" upper="1.5707963267948966" velocity="1.95" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-1.1080972450961724" soft_upper_limit="1.5007963267948965" />
  </joint>
  <link name="arm_right_2_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.030432 0.000229 -0.005942" />
      <mass value="1.800397" />
      <inertia ixx="0.001809" ixy="1.5e-05" ixz="0.000254" iyy="0.004333" iyz="1.4e-05" izz="0.004341" />
    </inertial>
  </link>
  <joint name="arm_right_2_joint" type="revolute">
    <parent link="arm_right_1_link" />
    <child link="arm_right_2_link" />
    <origin rpy="-1.5707963267948966 0.0 0.0" xyz="0.125 -0.0195 -0.031" />
    <axis xyz="0 0 1" />
    <limit effort="43.0" lower="-1.1780972450961724" upper="1.5707963267948966" velocity="1.95" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-1.1080972450961724" soft_upper_limit="1.5007963267948965" />
  </joint>
  <link name="arm_right_3_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.007418 -0.004361 -0.134194" />
      <mass value="1.8" />
      <inertia ixx="0.019541" ixy="-0.000105" ixz="-0.001717" iyy="0.019936" iyz="0.000852" izz="0.002864" />
    </inertial>
  </link>
  <joint name="arm_right_3_joint" type="revolute">
    <parent link="arm_right_2_link" />
    <child link="arm_right_3_link" />
    <origin rpy="-1.5707963267948966 0.0 1.5707963267948966" xyz="0.0895 0.0 -0.0015" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-0.7853981633974483" upper="3.9269908169872414" velocity="2.35" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-0.7153981633974482" soft_upper_limit="3.8569908169872416" />
  </joint>
  <link name="arm_right_4_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.095658 0.014666 0.018133" />
      <mass value="1.432697" />
      <inertia ixx="0.002040" ixy="0.000725" ixz="-0.00115" iyy="0.008424" iyz="-0.000204" izz="0.008686" />
    </inertial>
  </link>
  <joint name="arm_right_4_joint" type="revolute">
    <parent link="arm_right_3_link" />
    <child link="arm_right_4_link" />
    <origin rpy="-1.5707963267948966 -1.5707963267948966 0.0" xyz="-0.02 -0.027 -0.222" />
    <axis xyz="0 0 1" />
    <limit effort="26" lower="-0.39269908169872414" upper="2.356194490192345" velocity="2.35" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-0.32269908169872413" soft_upper_limit="2.286194490192345" />
  </joint>
  <link name="arm_right_5_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.001078 -0.000151 -0.077173" />
      <mass value="1.655819" />
      <inertia ixx="0.00613800000" ixy="-0.00000400000" ixz="0.00015600000" iyy="0.00564000000" iyz="0.00002200000" izz="0.00179700000" />
    </inertial>
  </link>
  <joint name="arm_right_5_joint" type="revolute">
    <parent link="arm_right_4_link" />
    <child link="arm_right_5_link" />
    <origin rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966" xyz="-0.162 0.02 0.027" />
    <axis xyz="0 0 1" />
    <limit effort="3" lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.95" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-2.0743951023931952" soft_upper_limit="2.0743951023931952" />
  </joint>
  <link name="arm_right_6_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.000153 -0.003122 0.000183" />
      <mass value="0.370063" />
      <inertia ixx="0.00021500000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00017000000" iyz="0.00000200000" izz="0.00017400000" />
    </inertial>
  </link>
  <joint name="arm_right_6_joint" type="revolute">
    <parent link="arm_right_5_link" />
    <child link="arm_right_6_link" />
    <origin rpy="0.0 -1.5707963267948966 -1.5707963267948966" xyz="0 0 0.15" />
    <axis xyz="0 0 1" />
    <limit effort="6.6" lower="-1.413716694115407" upper="1.413716694115407" velocity="1.76" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-1.3937166941154069" soft_upper_limit="1.3937166941154069" />
  </joint>
  <link name="arm_right_7_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.000010 -0.000003 -0.007774" />
      <mass value="0.234252" />
      <inertia ixx="0.00014200000" ixy="0.00000000000" ixz="0.00000000000" iyy="0.00011300000" iyz="0.00000000000" izz="0.00005200000" />
    </inertial>
  </link>
  <joint name="arm_right_7_joint" type="revolute">
    <parent link="arm_right_6_link" />
    <child link="arm_right_7_link" />
    <origin rpy="1.5707963267948966 0.0 1.5707963267948966" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="6.6" lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.76" />
    <dynamics damping="1.0" friction="1.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-2.0743951023931952" soft_upper_limit="2.0743951023931952" />
  </joint>
  <link name="arm_right_tool_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="arm_right_tool_joint" type="fixed">
    <parent link="arm_right_7_link" />
    <child link="arm_right_tool_link" />
    <origin rpy="1.5707963267948966 -1.5707963267948966 3.141592653589793" xyz="0 0 0.046" />
  </joint>
  <link name="wrist_right_ft_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="wrist_right_ft_joint" type="fixed">
    <parent link="arm_right_tool_link" />
    <child link="wrist_right_ft_link" />
    <origin rpy="1.5707963267948966 0 1.5707963267948966" xyz="0.00785 0 0" />
  </joint>
  <link name="wrist_right_ft_tool_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="wrist_right_tool_joint" type="fixed">
    <parent link="wrist_right_ft_link" />
    <child link="wrist_right_ft_tool_link" />
    <origin rpy="-1.5707963267948966 -1.5707963267948966 0" xyz="0 0 0.012725" />
  </joint>
  <link name="hand_right_tool_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0001" />
      <inertia ixx="0.00001" ixy="0.0" ixz="0.0" iyy="0.00001" iyz="0.0" izz="0.00001" />
    </inertial>
  </link>
  <joint name="hand_right_tool_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="wrist_right_ft_tool_link" />
    <child link="hand_right_tool_link" />
    <axis xyz="0 0 0" />
  </joint>
  <joint name="hand_right_palm_joint" type="fixed">
    <parent link="wrist_right_ft_tool_link" />
    <child link="hand_right_palm_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <link name="hand_right_palm_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0641 -0.0022 0.0021" />
      <mass value="0.4" />
      <inertia ixx="0.000305100" ixy="0.000005037" ixz="0.000015302" iyy="0.000811920" iyz="0.000007622" izz="0.000655851" />
    </inertial>
  </link>
  <joint name="hand_right_thumb_joint" type="revolute">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_thumb_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-2.6179938779914944" upper="6.283185307179586" velocity="3.35" />
    <dynamics damping="0.5" friction="0.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-2.6179938779914944" soft_upper_limit="6.283185307179586" />
  </joint>
  <link name="hand_right_thumb_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_index_joint" type="revolute">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_index_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-3.0543261909900767" upper="6.806784082777885" velocity="3.35" />
    <dynamics damping="0.5" friction="0.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-3.0543261909900767" soft_upper_limit="6.806784082777885" />
  </joint>
  <link name="hand_right_index_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_mrl_joint" type="revolute">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_mrl_link" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-2.530727415391778" upper="9.250245035569947" velocity="3.56" />
    <dynamics damping="0.5" friction="0.0" />
    <safety_controller k_position="20" k_velocity="20" soft_lower_limit="-2.530727415391778" soft_upper_limit="9.250245035569947" />
  </joint>
  <link name="hand_right_mrl_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.05" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_thumb_abd_joint" type="revolute">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_thumb_abd_link" />
    <origin rpy="0 -1.1344640137963142 0" xyz="0.0901 0.0134 0.038" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="1.5707963267948966" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_thumb_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0132 0.0037 -0.0017" />
      <mass value="0.014" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_thumb_virtual_1_joint" type="revolute">
    <parent link="hand_right_thumb_abd_link" />
    <child link="hand_right_thumb_virtual_1_link" />
    <origin rpy="-1.1442378576074825 0 0" xyz="0.0225 0.003 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_thumb_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_thumb_flex_1_joint" type="revolute">
    <parent link="hand_right_thumb_virtual_1_link" />
    <child link="hand_right_thumb_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_thumb_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_thumb_virtual_2_joint" type="revolute">
    <parent link="hand_right_thumb_flex_1_link" />
    <child link="hand_right_thumb_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_thumb_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_thumb_flex_2_joint" type="revolute">
    <parent link="hand_right_thumb_virtual_2_link" />
    <child link="hand_right_thumb_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_thumb_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_index_abd_joint" type="revolute">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_index_abd_link" />
    <origin rpy="-1.5707963267948966 -0.5235987755982988 0" xyz="0.1265 0.0042 0.0265" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_index_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_index_virtual_1_joint" type="revolute">
    <parent link="hand_right_index_abd_link" />
    <child link="hand_right_index_virtual_1_link" />
    <origin rpy="1.5707963267948966 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_index_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_index_flex_1_joint" type="revolute">
    <parent link="hand_right_index_virtual_1_link" />
    <child link="hand_right_index_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_index_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_index_virtual_2_joint" type="revolute">
    <parent link="hand_right_index_flex_1_link" />
    <child link="hand_right_index_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_index_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_index_flex_2_joint" type="revolute">
    <parent link="hand_right_index_virtual_2_link" />
    <child link="hand_right_index_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_index_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_index_virtual_3_joint" type="revolute">
    <parent link="hand_right_index_flex_2_link" />
    <child link="hand_right_index_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_index_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_index_flex_3_joint" type="revolute">
    <parent link="hand_right_index_virtual_3_link" />
    <child link="hand_right_index_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_index_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_middle_abd_joint" type="revolute">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_middle_abd_link" />
    <origin rpy="-1.5707963267948966 0 0" xyz="0.1335 0.0042 0.007" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_middle_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_middle_virtual_1_joint" type="revolute">
    <parent link="hand_right_middle_abd_link" />
    <child link="hand_right_middle_virtual_1_link" />
    <origin rpy="1.5707963267948966 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_middle_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_middle_flex_1_joint" type="revolute">
    <parent link="hand_right_middle_virtual_1_link" />
    <child link="hand_right_middle_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_middle_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_middle_virtual_2_joint" type="revolute">
    <parent link="hand_right_middle_flex_1_link" />
    <child link="hand_right_middle_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_middle_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_middle_flex_2_joint" type="revolute">
    <parent link="hand_right_middle_virtual_2_link" />
    <child link="hand_right_middle_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_middle_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_middle_virtual_3_joint" type="revolute">
    <parent link="hand_right_middle_flex_2_link" />
    <child link="hand_right_middle_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_middle_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_middle_flex_3_joint" type="revolute">
    <parent link="hand_right_middle_virtual_3_link" />
    <child link="hand_right_middle_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_middle_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_ring_abd_joint" type="revolute">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_ring_abd_link" />
    <origin rpy="-1.5707963267948966 0.2617993877991494 0" xyz="0.1265 0.0042 -0.0125" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_ring_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_ring_virtual_1_joint" type="revolute">
    <parent link="hand_right_ring_abd_link" />
    <child link="hand_right_ring_virtual_1_link" />
    <origin rpy="1.5707963267948966 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_ring_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_ring_flex_1_joint" type="revolute">
    <parent link="hand_right_ring_virtual_1_link" />
    <child link="hand_right_ring_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_ring_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_ring_virtual_2_joint" type="revolute">
    <parent link="hand_right_ring_flex_1_link" />
    <child link="hand_right_ring_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_ring_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_ring_flex_2_joint" type="revolute">
    <parent link="hand_right_ring_virtual_2_link" />
    <child link="hand_right_ring_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_ring_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_ring_virtual_3_joint" type="revolute">
    <parent link="hand_right_ring_flex_2_link" />
    <child link="hand_right_ring_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_ring_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_ring_flex_3_joint" type="revolute">
    <parent link="hand_right_ring_virtual_3_link" />
    <child link="hand_right_ring_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_ring_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_little_abd_joint" type="revolute">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_little_abd_link" />
    <origin rpy="-1.5707963267948966 0.5235987755982988 0" xyz="0.1165 0.0042 -0.032" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="-0.5235987755982988" upper="0.5235987755982988" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_little_abd_link">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0018 0.0 0.0028" />
      <mass value="0.018" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_little_virtual_1_joint" type="revolute">
    <parent link="hand_right_little_abd_link" />
    <child link="hand_right_little_virtual_1_link" />
    <origin rpy="1.5707963267948966 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_little_virtual_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_little_flex_1_joint" type="revolute">
    <parent link="hand_right_little_virtual_1_link" />
    <child link="hand_right_little_flex_1_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_little_flex_1_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_little_virtual_2_joint" type="revolute">
    <parent link="hand_right_little_flex_1_link" />
    <child link="hand_right_little_virtual_2_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_little_virtual_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_little_flex_2_joint" type="revolute">
    <parent link="hand_right_little_virtual_2_link" />
    <child link="hand_right_little_flex_2_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_little_flex_2_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0047 0.0031 0.0" />
      <mass value="0.009" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_little_virtual_3_joint" type="revolute">
    <parent link="hand_right_little_flex_2_link" />
    <child link="hand_right_little_virtual_3_link" />
    <origin rpy="0 0 0" xyz="0.009 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_little_virtual_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0065 0 0" />
      <mass value="0.01" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <joint name="hand_right_little_flex_3_joint" type="revolute">
    <parent link="hand_right_little_virtual_3_link" />
    <child link="hand_right_little_flex_3_link" />
    <origin rpy="0 0 0" xyz="0.013 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="2.0" lower="0.0" upper="0.7853981633974483" velocity="2.0" />
    <dynamics damping="0.5" friction="0.0" />
  </joint>
  <link name="hand_right_little_flex_3_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0096 0.003 0.0" />
      <mass value="0.015" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
  </link>
  <link name="hand_right_grasping_frame">
    <inertial>
      <mass value="0.0" />
      <origin xyz="0 0 0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0" izz="0.0" />
    </inertial>
  </link>
  <joint name="hand_right_grasping_fixed_joint" type="fixed">
    <parent link="hand_right_palm_link" />
    <child link="hand_right_grasping_frame" />
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.13 0.02 0" />
  </joint>
  <joint name="hand_right_safety_box_joint" type="fixed">
    <parent link="wrist_right_ft_tool_link" />
    <child link="hand_right_safety_box" />
    <origin rpy="0 0 0" xyz="0.1 0.02 0.02" />
  </joint>
  <link name="hand_right_safety_box">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0001" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
  <joint name="rgbd_laser_joint" type="fixed">
    <parent link="base_footprint" />
    <child link="rgbd_laser_link" />
    <origin rpy="0 0 0" xyz="-0.9 0 0" />
  </joint>
  <link name="rgbd_laser_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0001" />
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001" />
    </inertial>
  </link>
</robot>
