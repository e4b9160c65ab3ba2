<?xml version="1.0"?>
<!-- finger_edu.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="fingeredu">
  <material name="fingeredu_material">
    <color rgba="0.6 0.6 0.6 1.0" />
  </material>
  <link name="base_link" />
  <link name="finger_base_link" />
  <link name="finger_upper_link" />
  <link name="finger_middle_link" />
  <link name="finger_lower_link" />
  <link name="finger_tip_link" />
  <joint name="finger_lower_to_tip_joint" type="fixed">
    <parent link="finger_lower_link" />
    <child link="finger_tip_link" />
    <origin xyz="0 -0.008 -0.16" />
  </joint>
  <joint name="finger_base_to_upper_joint" type="revolute">
    <parent link="finger_base_link" />
    <child link="finger_upper_link" />
    <limit effort="1000" lower="-1.57079632679" upper="1.57079632679" velocity="1000" />
    <axis xyz="-1 0 0" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <joint name="finger_upper_to_middle_joint" type="revolute">
    <parent link="finger_upper_link" />
    <child link="finger_middle_link" />
    <limit effort="1000" lower="-1.57079632679" upper="1.57079632679" velocity="1000" />
    <axis xyz="0 1 0" />
    <origin rpy="0 0 0" xyz="0 -0.014 0" />
  </joint>
  <joint name="finger_middle_to_lower_joint" type="revolute">
    <parent link="finger_middle_link" />
    <child link="finger_lower_link" />
    <limit effort="1000" lower="-3.14159265359" upper="3.14159265359" velocity="1000" />
    <axis xyz="0 1 0" />
    <origin rpy="0 0 0" xyz="0 -0.03745 -0.16" />
  </joint>
  <joint name="base_to_finger" type="fixed">
    <parent link="base_link" />
    <child link="finger_base_link" />
    <origin xyz="0 0 0.283" />
  </joint>
</robot>
