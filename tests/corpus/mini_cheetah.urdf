<?xml version="1.0"?>
<!-- mini_cheetah.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="mini_cheetah">
  <link name="body" />
  <joint name="torso_to_abduct_fr_j" type="continuous">
    <axis xyz="1 0 0" />
    <origin rpy="0 0 0" xyz="0.19 -0.049 0.0" />
    <parent link="body" />
    <child link="abduct_fr" />
  </joint>
  <link name="abduct_fr" />
  <joint name="abduct_fr_to_thigh_fr_j" type="continuous">
    <axis xyz="0 -1 0" />
    <origin rpy="0.0 0.0 0.0" xyz="0.0 -0.062 0.00" />
    <parent link="abduct_fr" />
    <child link="thigh_fr" />
  </joint>
  <link name="thigh_fr" />
  <joint name="thigh_fr_to_knee_fr_j" type="continuous">
    <axis xyz="0 -1 0" />
    <origin rpy="0.0 0 0.0" xyz="0.0 0.0 -0.209" />
    <parent link="thigh_fr" />
    <child link="shank_fr" />
  </joint>
  <link name="shank_fr" />
  <link name="toe_fr">
    <contact>
      <friction_anchor />
      <stiffness value="30000.0" />
      <damping value="1000.0" />
      <spinning_friction value="0.3" />
      <lateral_friction value="3.0" />
    </contact>
  </link>
  <joint name="toe_fr_joint" type="fixed">
    <parent link="shank_fr" />
    <child link="toe_fr" />
    <origin xyz="0 0 -0.18" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <joint name="torso_to_abduct_fl_j" type="continuous">
    <axis xyz="1 0 0" />
    <origin rpy="0 0 0" xyz="0.19 0.049 0.0" />
    <parent link="body" />
    <child link="abduct_fl" />
  </joint>
  <link name="abduct_fl" />
  <joint name="abduct_fl_to_thigh_fl_j" type="continuous">
    <axis xyz="0 -1 0" />
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.062 0.00" />
    <parent link="abduct_fl" />
    <child link="thigh_fl" />
  </joint>
  <link name="thigh_fl" />
  <joint name="thigh_fl_to_knee_fl_j" type="continuous">
    <axis xyz="0 -1 0" />
    <origin rpy="0.0 0 0.0" xyz="0.0 0.0 -0.209" />
    <parent link="thigh_fl" />
    <child link="shank_fl" />
  </joint>
  <link name="shank_fl" />
  <link name="toe_fl">
    <contact>
      <friction_anchor />
      <stiffness value="30000.0" />
      <damping value="1000.0" />
      <spinning_friction value="0.3" />
      <lateral_friction value="3.0" />
    </contact>
  </link>
  <joint name="toe_fl_joint" type="fixed">
    <parent link="shank_fl" />
    <child link="toe_fl" />
    <origin xyz="0 0 -0.18" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <joint name="torso_to_abduct_hr_j" type="continuous">
    <axis xyz="1 0 0" />
    <origin rpy="0 0 0" xyz="-0.19 -0.049 0.0" />
    <parent link="body" />
    <child link="abduct_hr" />
  </joint>
  <link name="abduct_hr" />
  <joint name="abduct_hr_to_thigh_hr_j" type="continuous">
    <axis xyz="0 -1 0" />
    <origin rpy="0.0 0.0 0.0" xyz="0.0 -0.062 0.00" />
    <parent link="abduct_hr" />
    <child link="thigh_hr" />
  </joint>
  <link name="thigh_hr" />
  <joint name="thigh_hr_to_knee_hr_j" type="continuous">
    <axis xyz="0 -1 0" />
    <origin rpy="0.0 0 0.0" xyz="0.0 0.0 -0.209" />
    <parent link="thigh_hr" />
    <child link="shank_hr" />
  </joint>
  <link name="shank_hr" />
  <link name="toe_hr">
    <contact>
      <friction_anchor />
      <stiffness value="30000.0" />
      <damping value="1000.0" />
      <spinning_friction value="0.3" />
      <lateral_friction value="3.0" />
    </contact>
  </link>
  <joint name="toe_hr_joint" type="fixed">
    <parent link="shank_hr" />
    <child link="toe_hr" />
    <origin xyz="0 0 -0.18" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <joint name="torso_to_abduct_hl_j" type="continuous">
    <axis xyz="1 0 0" />
    <origin rpy="0 0 0" xyz="-0.19 0.049 0.0" />
    <parent link="body" />
    <child link="abduct_hl" />
  </joint>
  <link name="abduct_hl" />
  <joint name="abduct_hl_to_thigh_hl_j" type="continuous">
    <axis xyz="0 -1 0" />
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.062 0.00" />
    <parent link="abduct_hl" />
    <child link="thigh_hl" />
  </joint>
  <link name="thigh_hl" />
  <joint name="thigh_hl_to_knee_hl_j" type="continuous">
    <axis xyz="0 -1 0" />
    <origin rpy="0.0 0 0.0" xyz="0.0 0.0 -0.209" />
    <parent link="thigh_hl" />
    <child link="shank_hl" />
  </joint>
  <link name="shank_hl" />
  <link name="toe_hl">
    <contact>
      <friction_anchor />
      <stiffness value="30000.0" />
      <damping value="1000.0" />
      <spinning_friction value="0.3" />
      <lateral_friction value="3.0" />
    </contact>
  </link>
  <joint name="toe_hl_joint" type="fixed">
    <parent link="shank_hl" />
    <child link="toe_hl" />
    <origin xyz="0 0 -0.18" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
</robot>
