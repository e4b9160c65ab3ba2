<?xml version="1.0"?>
<!-- anymal_b.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="anymal">
  <material name="black">
    <color rgba="0.0 0.0 0.0 1.0" />
  </material>
  <material name="blue">
    <color rgba="0.0 0.0 0.8 1.0" />
  </material>
  <material name="green">
    <color rgba="0.0 0.8 0.0 1.0" />
  </material>
  <material name="grey">
    <color rgba="0.2 0.2 0.2 1.0" />
  </material>
  <material name="light_grey">
    <color rgba="0.4 0.4 0.4 1.0" />
  </material>
  <material name="orange">
    <color rgba="1.0 0.423529411765 0.0392156862745 1.0" />
  </material>
  <material name="brown">
    <color rgba="0.870588235294 0.811764705882 0.764705882353 1.0" />
  </material>
  <material name="red">
    <color rgba="0.8 0.0 0.0 1.0" />
  </material>
  <material name="white">
    <color rgba="1.0 1.0 1.0 1.0" />
  </material>
  <material name="anymal_material">
    <color rgba="0.7 0.7 0.7 1." />
  </material>
  <link name="base" />
  <joint name="base_to_base_inertia" type="fixed">
    <parent link="base" />
    <child link="base_inertia" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <link name="base_inertia" />
  <link name="LF_HIP" />
  <joint name="LF_HAA" type="revolute">
    <parent link="base" />
    <child link="LF_HIP" />
    <origin xyz="0.277 0.116 0.0" />
    <axis xyz="1 0 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="LF_THIGH" />
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP" />
    <child link="LF_THIGH" />
    <origin xyz="0.0635                    0.041                    0.0" />
    <axis xyz="0 1 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15.0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="LF_SHANK" />
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH" />
    <child link="LF_SHANK" />
    <origin xyz="0.0 0.109 -0.25" />
    <axis xyz="0 1 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15.0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <joint name="LF_SHANK_TO_ADAPTER" type="fixed">
    <parent link="LF_SHANK" />
    <child link="LF_ADAPTER" />
    <origin rpy="0.0 0.0 0.0" xyz="0.1 -0.02 0.0" />
  </joint>
  <link name="LF_ADAPTER" />
  <joint name="LF_ADAPTER_TO_FOOT" type="fixed">
    <parent link="LF_ADAPTER" />
    <child link="LF_FOOT" />
    <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 -0.32125" />
  </joint>
  <link name="LF_FOOT">
    <contact>
      <lateral_friction value="1.0" />
      <stiffness value="300000" />
      <damping value="15000" />
    </contact>
  </link>
  <link name="RF_HIP" />
  <joint name="RF_HAA" type="revolute">
    <parent link="base" />
    <child link="RF_HIP" />
    <origin xyz="0.277 -0.116 0.0" />
    <axis xyz="1 0 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="RF_THIGH" />
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP" />
    <child link="RF_THIGH" />
    <origin xyz="0.0635                    -0.041                    0.0" />
    <axis xyz="0 1 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15.0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="RF_SHANK" />
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH" />
    <child link="RF_SHANK" />
    <origin xyz="0.0 -0.109 -0.25" />
    <axis xyz="0 1 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15.0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <joint name="RF_SHANK_TO_ADAPTER" type="fixed">
    <parent link="RF_SHANK" />
    <child link="RF_ADAPTER" />
    <origin rpy="-0.0 0.0 -0.0" xyz="0.1 0.02 0.0" />
  </joint>
  <link name="RF_ADAPTER" />
  <joint name="RF_ADAPTER_TO_FOOT" type="fixed">
    <parent link="RF_ADAPTER" />
    <child link="RF_FOOT" />
    <origin rpy="-0.0 0.0 -0.0" xyz="0.0 -0.0 -0.32125" />
  </joint>
  <link name="RF_FOOT">
    <contact>
      <lateral_friction value="1.0" />
      <stiffness value="300000" />
      <damping value="15000" />
    </contact>
  </link>
  <link name="LH_HIP" />
  <joint name="LH_HAA" type="revolute">
    <parent link="base" />
    <child link="LH_HIP" />
    <origin xyz="-0.277 0.116 0.0" />
    <axis xyz="1 0 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="LH_THIGH" />
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP" />
    <child link="LH_THIGH" />
    <origin xyz="-0.0635                    0.041                    0.0" />
    <axis xyz="0 1 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15.0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="LH_SHANK" />
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH" />
    <child link="LH_SHANK" />
    <origin xyz="-0.0 0.109 -0.25" />
    <axis xyz="0 1 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15.0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <joint name="LH_SHANK_TO_ADAPTER" type="fixed">
    <parent link="LH_SHANK" />
    <child link="LH_ADAPTER" />
    <origin rpy="0.0 -0.0 -0.0" xyz="-0.1 -0.02 0.0" />
  </joint>
  <link name="LH_ADAPTER" />
  <joint name="LH_ADAPTER_TO_FOOT" type="fixed">
    <parent link="LH_ADAPTER" />
    <child link="LH_FOOT" />
    <origin rpy="0.0 -0.0 -0.0" xyz="-0.0 0.0 -0.32125" />
  </joint>
  <link name="LH_FOOT">
    <contact>
      <lateral_friction value="1.0" />
      <stiffness value="300000" />
      <damping value="15000" />
    </contact>
  </link>
  <link name="RH_HIP" />
  <joint name="RH_HAA" type="revolute">
    <parent link="base" />
    <child link="RH_HIP" />
    <origin xyz="-0.277 -0.116 0.0" />
    <axis xyz="1 0 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="RH_THIGH" />
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP" />
    <child link="RH_THIGH" />
    <origin xyz="-0.0635                    -0.041                    0.0" />
    <axis xyz="0 1 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15.0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="RH_SHANK" />
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH" />
    <child link="RH_SHANK" />
    <origin xyz="-0.0 -0.109 -0.25" />
    <axis xyz="0 1 0" />
    <limit command_effort="40" current="10" effort="80" gear_velocity="10" lower="-9.42" upper="9.42" velocity="15.0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <joint name="RH_SHANK_TO_ADAPTER" type="fixed">
    <parent link="RH_SHANK" />
    <child link="RH_ADAPTER" />
    <origin rpy="-0.0 -0.0 0.0" xyz="-0.1 0.02 0.0" />
  </joint>
  <link name="RH_ADAPTER" />
  <joint name="RH_ADAPTER_TO_FOOT" type="fixed">
    <parent link="RH_ADAPTER" />
    <child link="RH_FOOT" />
    <origin rpy="-0.0 -0.0 0.0" xyz="-0.0 -0.0 -0.32125" />
  </joint>
  <link name="RH_FOOT">
    <contact>
      <lateral_friction value="1.0" />
      <stiffness value="300000" />
      <damping value="15000" />
    </contact>
  </link>
  <link name="imu_link" />
  <joint name="imu_joint" type="fixed">
    <parent link="base" />
    <child link="imu_link" />
    <origin rpy="0 3.14159265359 0" xyz="0.038 0.06245 0.1837" />
  </joint>
</robot>
