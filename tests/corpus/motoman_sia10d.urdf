<?xml version="1.0"?>
<!-- motoman_sia10d.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="motoman_sia10d">
  <link name="world">
    <origin rpy="0 0 0" xyz="0 0 0" />
  </link>
  <link name="base_link" />
  <link name="link_s" />
  <link name="link_l" />
  <link name="link_e" />
  <link name="link_u" />
  <link name="link_r" />
  <link name="link_b" />
  <link name="link_t" />
  <joint name="world-base" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="world" />
    <child link="base_link" />
  </joint>
  <joint name="joint_s" type="revolute">
    <parent link="base_link" />
    <child link="link_s" />
    <origin rpy="0 0 0" xyz="0 0 0.36" />
    <axis xyz="0 0 1" />
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="2.9670" />
  </joint>
  <joint name="joint_l" type="revolute">
    <parent link="link_s" />
    <child link="link_l" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 1 0" />
    <limit effort="100" lower="-1.9198" upper="1.9198" velocity="2.9670" />
  </joint>
  <joint name="joint_e" type="revolute">
    <parent link="link_l" />
    <child link="link_e" />
    <origin rpy="0 0 0" xyz="0 0 0.36" />
    <axis xyz="0 0 1" />
    <limit effort="100" lower="-2.9670" upper="2.9670" velocity="2.9670" />
  </joint>
  <joint name="joint_u" type="revolute">
    <parent link="link_e" />
    <child link="link_u" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit effort="100" lower="-2.3561" upper="2.3561" velocity="2.9670" />
  </joint>
  <joint name="joint_r" type="revolute">
    <parent link="link_u" />
    <child link="link_r" />
    <origin rpy="0 0 0" xyz="0 0 0.360" />
    <axis xyz="0 0 -1" />
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="3.4906" />
  </joint>
  <joint name="joint_b" type="revolute">
    <parent link="link_r" />
    <child link="link_b" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 -1 0" />
    <limit effort="100" lower="-1.9198" upper="1.9198" velocity="3.4906" />
  </joint>
  <joint name="joint_t" type="revolute">
    <parent link="link_b" />
    <child link="link_t" />
    <origin rpy="0 0 0" xyz="0 0 0.155" />
    <axis xyz="0 0 -1" />
    <limit effort="100" lower="-3.1415" upper="3.1415" velocity="6.9813" />
  </joint>
  <link name="base" />
  <joint name="base_link-base" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.360" />
    <parent link="base_link" />
    <child link="base" />
  </joint>
</robot>
