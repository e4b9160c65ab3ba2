<?xml version="1.0"?>
<!-- abb_irb5400.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="abb_irb5400">
  <link name="base_link" />
  <link name="link_1" />
  <link name="link_2" />
  <link name="link_3" />
  <link name="link_4" />
  <link name="link_5" />
  <link name="link_5b" />
  <link name="link_6" />
  <link name="tool0" />
  <joint name="joint1" type="revolute">
    <parent link="base_link" />
    <child link="link_1" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="100" lower="-2.617" upper="2.617" velocity="2.3911" />
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link_1" />
    <child link="link_2" />
    <origin rpy="0 0 0" xyz="0.300 0 0.660" />
    <axis xyz="0 1 0" />
    <limit effort="100" lower="-1.396" upper="1.396" velocity="2.3911" />
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link_2" />
    <child link="link_3" />
    <origin rpy="0 0 0" xyz="0 0 1.200" />
    <axis xyz="0 1 0" />
    <limit effort="100" lower="-1.308" upper="1.308" velocity="2.3911" />
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link_3" />
    <child link="link_4" />
    <origin rpy="0 0 0" xyz="1.339 0 0.186" />
    <axis xyz="1 0 0" />
    <limit effort="100" lower="-6.0" upper="6.0" velocity="8.1157" />
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link_4" />
    <child link="link_5" />
    <origin rpy="0 0.6109 0" xyz="0.0693 0 0" />
    <axis xyz="1 0 0" />
    <limit effort="100" lower="-6.0" upper="6.0" velocity="6.1086" />
  </joint>
  <joint name="joint5b" type="revolute">
    <parent link="link_5" />
    <child link="link_5b" />
    <origin rpy="0 -1.2217 0" xyz=".106246 0 0.074394" />
    <axis xyz="1 0 0" />
    <limit effort="100" lower="-6.0" upper="6.0" velocity="6.1086" />
    <mimic joint="joint5" multiplier="-1.0" offset="0" />
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link_5b" />
    <child link="link_6" />
    <origin rpy="0 0.6109 0" xyz="0.0672 0 -0.0470" />
    <axis xyz="1 0 0" />
    <limit effort="100" lower="-6.0" upper="6.0" velocity="9.3375" />
  </joint>
  <joint name="joint_6-tool0" type="fixed">
    <parent link="link_6" />
    <child link="tool0" />
    <origin rpy="0 1.57079632679 0" xyz="0 0 0" />
  </joint>
  <link name="base" />
  <joint name="base_link-base" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="base_link" />
    <child link="base" />
  </joint>
</robot>
