<?xml version="1.0"?>
<!-- hyq.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="hyq">
  <material name="white">
    <color rgba="1 1 1 1" />
  </material>
  <material name="black">
    <color rgba="0 0 0 1" />
  </material>
  <joint name="floating_base" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="base_link" />
    <child link="trunk" />
  </joint>
  <link name="base_link" />
  <link name="trunk" />
  <joint name="lf_haa_joint" type="revolute">
    <origin rpy="0 1.57079632679 3.14159265359" xyz="0.3735 0.207 0" />
    <parent link="trunk" />
    <child link="lf_hipassembly" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-1.2217304764" upper="0.436332312999" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-1.2217304764" soft_upper_limit="0.436332312999" />
  </joint>
  <joint name="lf_hfe_joint" type="revolute">
    <origin rpy="1.57079632679 0 0" xyz="0.08 0 0" />
    <parent link="lf_hipassembly" />
    <child link="lf_upperleg" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-0.872664625997" upper="1.2217304764" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-0.872664625997" soft_upper_limit="1.2217304764" />
  </joint>
  <joint name="lf_kfe_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0.35 0 0" />
    <parent link="lf_upperleg" />
    <child link="lf_lowerleg" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-2.44346095279" upper="-0.349065850399" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-2.44346095279" soft_upper_limit="-0.349065850399" />
  </joint>
  <joint name="lf_foot_joint" type="fixed">
    <origin rpy="1.57079632679 0 -1.57079632679" xyz="0.346 0 0" />
    <parent link="lf_lowerleg" />
    <child link="lf_foot" />
  </joint>
  <link name="lf_hipassembly" />
  <link name="lf_upperleg" />
  <link name="lf_lowerleg" />
  <link name="lf_foot">
    <contact>
      <lateral_friction value="1" />
      <stiffness value="30000" />
      <damping value="1000" />
    </contact>
  </link>
  <joint name="rf_haa_joint" type="revolute">
    <origin rpy="0 1.57079632679 0" xyz="0.3735 -0.207 0" />
    <parent link="trunk" />
    <child link="rf_hipassembly" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-1.2217304764" upper="0.436332312999" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-1.2217304764" soft_upper_limit="0.436332312999" />
  </joint>
  <joint name="rf_hfe_joint" type="revolute">
    <origin rpy="-1.57079632679 0 0" xyz="0.08 0 0" />
    <parent link="rf_hipassembly" />
    <child link="rf_upperleg" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-0.872664625997" upper="1.2217304764" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-0.872664625997" soft_upper_limit="1.2217304764" />
  </joint>
  <joint name="rf_kfe_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0.35 0 0" />
    <parent link="rf_upperleg" />
    <child link="rf_lowerleg" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-2.44346095279" upper="-0.349065850399" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-2.44346095279" soft_upper_limit="-0.349065850399" />
  </joint>
  <joint name="rf_foot_joint" type="fixed">
    <origin rpy="1.57079632679 0 -1.57079632679" xyz="0.346 0 0" />
    <parent link="rf_lowerleg" />
    <child link="rf_foot" />
  </joint>
  <link name="rf_hipassembly" />
  <link name="rf_upperleg" />
  <link name="rf_lowerleg" />
  <link name="rf_foot">
    <contact>
      <lateral_friction value="1" />
      <stiffness value="30000" />
      <damping value="1000" />
    </contact>
  </link>
  <joint name="lh_haa_joint" type="revolute">
    <origin rpy="0 1.57079632679 3.14159265359" xyz="-0.3735 0.207 0" />
    <parent link="trunk" />
    <child link="lh_hipassembly" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-1.2217304764" upper="0.436332312999" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-1.2217304764" soft_upper_limit="0.436332312999" />
  </joint>
  <joint name="lh_hfe_joint" type="revolute">
    <origin rpy="1.57079632679 0 0" xyz="0.08 0 0" />
    <parent link="lh_hipassembly" />
    <child link="lh_upperleg" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-1.2217304764" upper="0.872664625997" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-1.2217304764" soft_upper_limit="0.872664625997" />
  </joint>
  <joint name="lh_kfe_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0.35 0 0" />
    <parent link="lh_upperleg" />
    <child link="lh_lowerleg" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="0.349065850399" upper="2.44346095279" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="0.349065850399" soft_upper_limit="2.44346095279" />
  </joint>
  <joint name="lh_foot_joint" type="fixed">
    <origin rpy="1.57079632679 0 -1.57079632679" xyz="0.346 0 0" />
    <parent link="lh_lowerleg" />
    <child link="lh_foot" />
  </joint>
  <link name="lh_hipassembly" />
  <link name="lh_upperleg" />
  <link name="lh_lowerleg" />
  <link name="lh_foot">
    <contact>
      <lateral_friction value="1" />
      <stiffness value="30000" />
      <damping value="1000" />
    </contact>
  </link>
  <joint name="rh_haa_joint" type="revolute">
    <origin rpy="0 1.57079632679 0" xyz="-0.3735 -0.207 0" />
    <parent link="trunk" />
    <child link="rh_hipassembly" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-1.2217304764" upper="0.436332312999" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-1.2217304764" soft_upper_limit="0.436332312999" />
  </joint>
  <joint name="rh_hfe_joint" type="revolute">
    <origin rpy="-1.57079632679 0 0" xyz="0.08 0 0" />
    <parent link="rh_hipassembly" />
    <child link="rh_upperleg" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="-1.2217304764" upper="0.872664625997" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="-1.2217304764" soft_upper_limit="0.872664625997" />
  </joint>
  <joint name="rh_kfe_joint" type="revolute">
    <origin rpy="0 0 0" xyz="0.35 0 0" />
    <parent link="rh_upperleg" />
    <child link="rh_lowerleg" />
    <axis xyz="0 0 1" />
    <limit effort="150" lower="0.349065850399" upper="2.44346095279" velocity="12.0" />
    <dynamics damping="0.1" friction="0" />
    <safety_controller k_position="50" k_velocity="10" soft_lower_limit="0.349065850399" soft_upper_limit="2.44346095279" />
  </joint>
  <joint name="rh_foot_joint" type="fixed">
    <origin rpy="1.57079632679 0 -1.57079632679" xyz="0.346 0 0" />
    <parent link="rh_lowerleg" />
    <child link="rh_foot" />
  </joint>
  <link name="rh_hipassembly" />
  <link name="rh_upperleg" />
  <link name="rh_lowerleg" />
  <link name="rh_foot">
    <contact>
      <lateral_friction value="1" />
      <stiffness value="30000" />
      <damping value="1000" />
    </contact>
  </link>
  <joint name="trunk_imu_joint" type="fixed">
    <origin rpy="0 -3.14159265359 0" xyz="0.290 0.000 0.0999214" />
    <parent link="trunk" />
    <child link="trunk_imu" />
  </joint>
  <link name="trunk_imu" />
</robot>
