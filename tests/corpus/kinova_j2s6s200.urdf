<?xml version="1.0"?>
<!-- kinova_j2s6s200.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="kinova">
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
  <link name="base" />
  <link name="j2s6s200_link_base" />
  <joint name="jaco_mounting_block_to_j2s6s200_link_base" type="fixed">
    <parent link="base" />
    <child link="j2s6s200_link_base" />
    <axis xyz="0 0 0" />
    <limit effort="0" lower="0" upper="0" velocity="0" />
    <origin rpy="0 0 1.57079632679" xyz="0.000 0.000 0.000" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="j2s6s200_link_1" />
  <joint name="j2s6s200_joint_1" type="continuous">
    <parent link="j2s6s200_link_base" />
    <child link="j2s6s200_link_1" />
    <axis xyz="0 0 1" />
    <limit effort="40" lower="-6.28318530718" upper="6.28318530718" velocity="0.628318530718" />
    <origin rpy="0 3.14159265359 0" xyz="0 0 0.15675" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="j2s6s200_link_2" />
  <joint name="j2s6s200_joint_2" type="revolute">
    <parent link="j2s6s200_link_1" />
    <child link="j2s6s200_link_2" />
    <axis xyz="0 0 1" />
    <limit effort="80" lower="0.820304748437" upper="5.46288055874" velocity="0.628318530718" />
    <origin rpy="-1.57079632679 0 3.14159265359" xyz="0 0.0016 -0.11875" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="j2s6s200_link_3" />
  <joint name="j2s6s200_joint_3" type="revolute">
    <parent link="j2s6s200_link_2" />
    <child link="j2s6s200_link_3" />
    <axis xyz="0 0 1" />
    <limit effort="40" lower="0.331612557879" upper="5.9515727493" velocity="0.628318530718" />
    <origin rpy="0 3.14159265359 0" xyz="0 -0.410 0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="j2s6s200_link_4" />
  <joint name="j2s6s200_joint_4" type="continuous">
    <parent link="j2s6s200_link_3" />
    <child link="j2s6s200_link_4" />
    <axis xyz="0 0 1" />
    <limit effort="20" lower="-6.28318530718" upper="6.28318530718" velocity="0.837758040957" />
    <origin rpy="-1.57079632679 0 3.14159265359" xyz="0 0.2073 -0.0114" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="j2s6s200_link_5" />
  <joint name="j2s6s200_joint_5" type="revolute">
    <parent link="j2s6s200_link_4" />
    <child link="j2s6s200_link_5" />
    <axis xyz="0 0 1" />
    <limit effort="20" lower="0.523598775598" upper="5.75958653158" velocity="0.837758040957" />
    <origin rpy="1.57079632679 0 3.14159265359" xyz="0 0 -0.10375" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="j2s6s200_link_6" />
  <joint name="j2s6s200_joint_6" type="continuous">
    <parent link="j2s6s200_link_5" />
    <child link="j2s6s200_link_6" />
    <axis xyz="0 0 1" />
    <limit effort="20" lower="-6.28318530718" upper="6.28318530718" velocity="0.837758040957" />
    <origin rpy="-1.57079632679 0 3.14159265359" xyz="0 0.10375 0" />
    <dynamics damping="0.0" friction="0.0" />
  </joint>
  <link name="j2s6s200_end_effector" />
  <joint name="j2s6s200_joint_end_effector" type="fixed">
    <parent link="j2s6s200_link_6" />
    <child link="j2s6s200_end_effector" />
    <axis xyz="0 0 0" />
    <limit effort="2000" lower="0" upper="0" velocity="1" />
    <origin rpy="3.14159265359 1.57079632679 0" xyz="0 0 -0.1600" />
  </joint>
  <link name="j2s6s200_link_finger_1" />
  <joint name="j2s6s200_joint_finger_1" type="fixed">
    <parent link="j2s6s200_link_6" />
    <child link="j2s6s200_link_finger_1" />
    <axis xyz="0 0 1" />
    <origin rpy="-1.570796327 .649262481663582 1.57079632679490" xyz="-0.0025 0.03095 -0.11482" />
    <limit effort="2" lower="0" upper="1.51" velocity="1" />
  </joint>
  <link name="j2s6s200_link_finger_tip_1" />
  <joint name="j2s6s200_joint_finger_tip_1" type="fixed">
    <parent link="j2s6s200_link_finger_1" />
    <child link="j2s6s200_link_finger_tip_1" />
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.044 -0.003 0" />
    <limit effort="2" lower="0" upper="2" velocity="1" />
  </joint>
  <link name="j2s6s200_link_finger_2" />
  <joint name="j2s6s200_joint_finger_2" type="fixed">
    <parent link="j2s6s200_link_6" />
    <child link="j2s6s200_link_finger_2" />
    <axis xyz="0 0 1" />
    <origin rpy="-1.570796327 .649262481663582 -1.57079632679490" xyz="-0.0025 -0.03095 -0.11482" />
    <limit effort="2" lower="0" upper="1.51" velocity="1" />
  </joint>
  <link name="j2s6s200_link_finger_tip_2" />
  <joint name="j2s6s200_joint_finger_tip_2" type="fixed">
    <parent link="j2s6s200_link_finger_2" />
    <child link="j2s6s200_link_finger_tip_2" />
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.044 -0.003 0" />
    <limit effort="2" lower="0" upper="2" velocity="1" />
  </joint>
</robot>
