<?xml version="1.0"?>
<!-- double_pendulum.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="2dof_planar">
  <link name="base_link" />
  <link name="link1" />
  <joint name="joint1" type="revolute">
    <origin xyz="0.0060872 0 0.035" rpy="0 0 0" />
    <parent link="base_link" />
    <child link="link1" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="0" effort="0" velocity="0" />
    <dynamics damping="0.05" />
  </joint>
  <link name="link2" />
  <joint name="joint2" type="revolute">
    <origin xyz="0.023 0 0.1" rpy="0 0 0" />
    <parent link="link1" />
    <child link="link2" />
    <axis xyz="1 0 0" />
    <limit lower="0" upper="0" effort="0" velocity="0" />
    <dynamics damping="0.05" />
  </joint>
</robot>
