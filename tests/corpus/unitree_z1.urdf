<?xml version="1.0"?>
<!-- unitree_z1.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="z1_description">
  <link name="world" />
  <joint name="base_static_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="world" />
    <child link="link00" />
  </joint>
  <link name="link00" />
  <joint name="joint1" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.0585" />
    <parent link="link00" />
    <child link="link01" />
    <axis xyz="0 0 1" />
    <dynamics damping="1.0" friction="1.0" />
    <limit effort="30.0" lower="-2.6179938779914944" upper="2.6179938779914944" velocity="3.1415" />
  </joint>
  <link name="link01" />
  <joint name="joint2" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.045" />
    <parent link="link01" />
    <child link="link02" />
    <axis xyz="0 1 0" />
    <dynamics damping="2.0" friction="2.0" />
    <limit effort="60.0" lower="0.0" upper="2.9670597283903604" velocity="3.1415" />
  </joint>
  <link name="link02" />
  <joint name="joint3" type="revolute">
    <origin rpy="0 0 0" xyz="-0.35 0 0" />
    <parent link="link02" />
    <child link="link03" />
    <axis xyz="0 1 0" />
    <dynamics damping="1.0" friction="1.0" />
    <limit effort="30.0" lower="-2.8797932657906435" upper="0.0" velocity="3.1415" />
  </joint>
  <link name="link03" />
  <joint name="joint4" type="revolute">
    <origin rpy="0 0 0" xyz="0.218 0 0.057" />
    <parent link="link03" />
    <child link="link04" />
    <axis xyz="0 1 0" />
    <dynamics damping="1.0" friction="1.0" />
    <limit effort="30.0" lower="-1.5184364492350666" upper="1.5184364492350666" velocity="3.1415" />
  </joint>
  <link name="link04" />
  <joint name="joint5" type="revolute">
    <origin rpy="0 0 0" xyz="0.07 0.0 0.0" />
    <parent link="link04" />
    <child link="link05" />
    <axis xyz="0 0 1" />
    <dynamics damping="1.0" friction="1.0" />
    <limit effort="30.0" lower="-1.3439035240356338" upper="1.3439035240356338" velocity="3.1415" />
  </joint>
  <link name="link05" />
  <joint name="joint6" type="revolute">
    <origin rpy="0 0 0" xyz="0.0492 0.0 0.0" />
    <parent link="link05" />
    <child link="link06" />
    <axis xyz="1 0 0" />
    <dynamics damping="1.0" friction="1.0" />
    <limit effort="30.0" lower="-2.792526803190927" upper="2.792526803190927" velocity="3.1415" />
  </joint>
  <link name="link06" />
</robot>
