<?xml version="1.0"?>
<!-- kinova_gen3_lite.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="KR7108-URDF" version="1.0">
  <link name="BASE" />
  <link name="SHOULDER" />
  <joint name="J0" type="revolute">
    <origin xyz="0 0 0.12825" rpy="0 0 0" />
    <parent link="BASE" />
    <child link="SHOULDER" />
    <axis xyz="0 0 1" />
    <limit lower="-2.76" upper="2.76" effort="10" velocity="0.35" />
    <calibration rising="0" falling="0" />
    <dynamics damping="0" friction="0" />
    <safety_controller soft_upper="0" soft_lower="0" k_position="0" k_velocity="0" />
  </joint>
  <link name="ARM" />
  <joint name="J1" type="revolute">
    <origin xyz="0 -0.03 0.115" rpy="1.5708 0 0" />
    <parent link="SHOULDER" />
    <child link="ARM" />
    <axis xyz="0 0 1" />
    <limit lower="-2.76" upper="2.76" effort="14" velocity="0.35" />
    <calibration rising="0" falling="0" />
    <dynamics damping="0" friction="0" />
    <safety_controller soft_upper="0" soft_lower="0" k_position="0" k_velocity="0" />
  </joint>
  <link name="FOREARM" />
  <joint name="J2" type="revolute">
    <origin xyz="0 0.28 0" rpy="-3.1416 0 0" />
    <parent link="ARM" />
    <child link="FOREARM" />
    <axis xyz="0 0 1" />
    <limit lower="-2.76" upper="2.76" effort="10" velocity="0.35" />
    <calibration rising="0" falling="0" />
    <dynamics damping="0" friction="0" />
    <safety_controller soft_upper="0" soft_lower="0" k_position="0" k_velocity="0" />
  </joint>
  <link name="LOWER_WRIST" />
  <joint name="J3" type="revolute">
    <origin xyz="0 -0.14 0.02" rpy="1.5708 0 0" />
    <parent link="FOREARM" />
    <child link="LOWER_WRIST" />
    <axis xyz="0 0 1" />
    <limit lower="-2.67" upper="2.67" effort="7" velocity="0.35" />
    <calibration rising="0" falling="0" />
    <dynamics damping="0" friction="0" />
    <safety_controller soft_upper="0" soft_lower="0" k_position="0" k_velocity="0" />
  </joint>
  <link name="UPPER_WRIST" />
  <joint name="J4" type="revolute">
    <origin xyz="0.0285 0 0.105" rpy="0 1.5708 0" />
    <parent link="LOWER_WRIST" />
    <child link="UPPER_WRIST" />
    <axis xyz="0 0 1" />
    <limit lower="-2.67" upper="2.67" effort="7" velocity="0.35" />
    <calibration rising="0" falling="0" />
    <dynamics damping="0" friction="0" />
    <safety_controller soft_upper="0" soft_lower="0" k_position="0" k_velocity="0" />
  </joint>
  <link name="END_EFFECTOR" />
  <joint name="J5" type="revolute">
    <origin xyz="-0.105 0 0.0285" rpy="0 -1.5708 0" />
    <parent link="UPPER_WRIST" />
    <child link="END_EFFECTOR" />
    <axis xyz="0 0 1" />
    <limit lower="-2.67" upper="2.67" effort="7" velocity="0.35" />
    <calibration rising="0" falling="0" />
    <dynamics damping="0" friction="0" />
    <safety_controller soft_upper="0" soft_lower="0" k_position="0" k_velocity="0" />
  </joint>
  <link name="DUMMY" />
  <joint name="END_EFFECTOR" type="fixed">
    <origin xyz="0 0 0.13" rpy="0 0 0" />
    <parent link="END_EFFECTOR" />
    <child link="DUMMY" />
    <axis xyz="0 0 1" />
    <limit lower="0" upper="0" effort="0" velocity="0" />
    <calibration rising="0" falling="0" />
    <dynamics damping="0" friction="0" />
    <safety_controller soft_upper="0" soft_lower="0" k_position="0" k_velocity="0" />
  </joint>
</robot>
