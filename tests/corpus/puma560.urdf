<?xml version="1.0"?>
<!-- puma560.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="Puma560">
  <material name="blue">
    <color rgba="0 0 0.8 0.8" />
  </material>
  <material name="red">
    <color rgba="0.8 0 0 0.8" />
  </material>
  <material name="green">
    <color rgba="0 0.8 0 0.8" />
  </material>
  <link name="link1" />
  <link name="link2" />
  <joint name="j1" type="revolute">
    <parent link="link1" />
    <child link="link2" />
    <origin rpy="1.570796325 0 0" xyz="0 0 0.6718" />
    <axis xyz="0 1 0" />
    <limit effort="1000.0" lower="-3.14159265" upper="3.14159265" velocity="0" />
  </joint>
  <link name="link3" />
  <joint name="j2" type="revolute">
    <parent link="link2" />
    <child link="link3" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
  <link name="link4" />
  <joint name="j3" type="revolute">
    <parent link="link3" />
    <child link="link4" />
    <origin rpy="0 0 -1.570796325" xyz="0.4318 -0.0203 0.1501" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
  <link name="link5" />
  <joint name="j4" type="revolute">
    <parent link="link4" />
    <child link="link5" />
    <origin rpy="1.570796325 0 1.570796325" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
  <link name="link6" />
  <joint name="j5" type="revolute">
    <parent link="link5" />
    <child link="link6" />
    <origin rpy="1.570796325 0 0" xyz="0 0 0.4331" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
  <link name="link7" />
  <joint name="j6" type="revolute">
    <parent link="link6" />
    <child link="link7" />
    <origin rpy="-1.570796325 0 0" xyz="0 0.0558 0" />
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="-1.570796325" upper="1.570796325" velocity="0" />
  </joint>
</robot>
