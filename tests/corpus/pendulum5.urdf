<?xml version="1.0"?>
<!-- pendulum5.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<!--
  Author: Erwin Coumans <erwincoumans@google.com>
  Contributers:
-->
<robot name="pendulum">
  <link name="world" />
  <material name="Blue">
    <color rgba="0.28 0.52 0.92 1.0" />
  </material>
  <link name="link0" />
  <joint name="joint0" type="continuous">
    <parent link="world" />
    <child link="link0" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="1 0 0" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="link1" />
  <joint name="joint1" type="continuous">
    <parent link="link0" />
    <child link="link1" />
    <origin rpy="0 0 0" xyz="0 0.5 0" />
    <axis xyz="1 0 0" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="link2" />
  <joint name="joint2" type="continuous">
    <parent link="link1" />
    <child link="link2" />
    <origin rpy="0 0 0" xyz="0 0.5 0" />
    <axis xyz="1 0 0" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="link3" />
  <joint name="joint3" type="continuous">
    <parent link="link2" />
    <child link="link3" />
    <origin rpy="0 0 0" xyz="0 0.5 0" />
    <axis xyz="1 0 0" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="link4" />
  <joint name="joint4" type="continuous">
    <parent link="link3" />
    <child link="link4" />
    <origin rpy="0 0 0" xyz="0 0.5 0" />
    <axis xyz="1 0 0" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
</robot>
