<?xml version="1.0"?>
<!-- human.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="human_36dof_ISB_model">
  <material name="body_color">
    <color rgba="0.0 0.0 0.8 1.0" />
  </material>
  <material name="body_color_R">
    <color rgba="0.8 0.0 0.0 1.0" />
  </material>
  <material name="body_color_L">
    <color rgba="0.0 0.8 0.0 1.0" />
  </material>
  <link name="middle_pelvis" />
  <joint name="left_hip_Z" type="revolute">
    <origin xyz="0.023 -0.1 -0.082" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="middle_pelvis" />
    <child link="left_upperleg_virtual" />
    <limit effort="185" velocity="12.0" lower="-1.047196667" upper="3.14159" />
  </joint>
  <link name="left_upperleg_virtual" />
  <joint name="left_hip_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="left_upperleg_virtual" />
    <child link="left_upperleg_virtual_2" />
    <limit effort="120" velocity="12.0" lower="-1.047196667" upper="1.570795" />
  </joint>
  <link name="left_upperleg_virtual_2" />
  <joint name="left_hip_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 -1 0" />
    <parent link="left_upperleg_virtual_2" />
    <child link="left_upperleg" />
    <limit effort="60" velocity="12.0" lower="-1.570795" upper="1.047196667" />
  </joint>
  <link name="left_upperleg" />
  <joint name="left_knee_Z" type="revolute">
    <origin xyz="0. -0.439 0." rpy="0 -0 0" />
    <axis xyz="0 0 -1" />
    <parent link="left_upperleg" />
    <child link="left_lowerleg" />
    <limit effort="130" velocity="18.6" lower="0" upper="3.14159" />
  </joint>
  <link name="left_lowerleg" />
  <joint name="left_ankle_Z" type="revolute">
    <origin xyz="0 -0.44 0" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_lowerleg" />
    <child link="left_foot_virtual" />
    <limit effort="126" velocity="12.7" lower="-1.570795" upper="0.7853975" />
  </joint>
  <link name="left_foot_virtual" />
  <joint name="left_ankle_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="-1 0 0" />
    <parent link="left_foot_virtual" />
    <child link="left_foot" />
    <limit effort="20" velocity="2.0" lower="-0.523598333" upper="0.785398" />
  </joint>
  <link name="left_foot" />
  <joint name="middle_lumbar_Z" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 0 -1" />
    <parent link="middle_pelvis" />
    <child link="middle_abdomen_virtual" />
    <limit effort="190" velocity="5.2" lower="-0.785398" upper="3.14159" />
  </joint>
  <link name="middle_abdomen_virtual" />
  <joint name="middle_lumbar_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="middle_abdomen_virtual" />
    <child link="middle_abdomen" />
    <limit effort="160" velocity="5.2" lower="-0.785398" upper="0.785398" />
  </joint>
  <link name="middle_abdomen" />
  <joint name="middle_thoracic_Z" type="revolute">
    <origin xyz="0 0.223 0" rpy="0 -0 0" />
    <axis xyz="0 0 -1" />
    <parent link="middle_abdomen" />
    <child link="middle_thorax_virtual" />
    <limit effort="190" velocity="5.2" lower="-0.392699" upper="1.0472" />
  </joint>
  <link name="middle_thorax_virtual" />
  <joint name="middle_thoracic_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="middle_thorax_virtual" />
    <child link="middle_thorax_virtual_2" />
    <limit effort="190" velocity="5.2" lower="-1.0472" upper="1.0472" />
  </joint>
  <link name="middle_thorax_virtual_2" />
  <joint name="middle_thoracic_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 1 0" />
    <parent link="middle_thorax_virtual_2" />
    <child link="middle_thorax" />
    <limit effort="185" velocity="2.0" lower="-1.0472" upper="1.0472" />
  </joint>
  <link name="middle_thorax" />
  <joint name="middle_cervical_Z" type="revolute">
    <origin xyz="0 0.25 0" rpy="0 -0 0" />
    <axis xyz="0 0 -1" />
    <parent link="middle_thorax" />
    <child link="middle_head_virtual" />
    <limit effort="100" velocity="8.7" lower="-1.5708" upper="1.5708" />
  </joint>
  <link name="middle_head_virtual" />
  <joint name="middle_cervical_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="middle_head_virtual" />
    <child link="middle_head_virtual_2" />
    <limit effort="100" velocity="8.7" lower="-1.5708" upper="1.5708" />
  </joint>
  <link name="middle_head_virtual_2" />
  <joint name="middle_cervical_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 1 0" />
    <parent link="middle_head_virtual_2" />
    <child link="middle_head" />
    <limit effort="100" velocity="8.7" lower="-1.5708" upper="1.5708" />
  </joint>
  <link name="middle_head" />
  <joint name="left_clavicle_joint_X" type="revolute">
    <origin xyz="0 0.176 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="middle_thorax" />
    <child link="left_clavicle" />
    <limit effort="100" velocity="14.0" lower="-0.349066" upper="1.0472" />
  </joint>
  <link name="left_clavicle" />
  <joint name="left_shoulder_Z" type="revolute">
    <origin xyz="0.008 -0.075 -0.21" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_clavicle" />
    <child link="left_upperarm_virtual" />
    <limit effort="92" velocity="17.6" lower="-3.14159" upper="3.14159" />
  </joint>
  <link name="left_upperarm_virtual" />
  <joint name="left_shoulder_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="left_upperarm_virtual" />
    <child link="left_upperarm_virtual_2" />
    <limit effort="71" velocity="6.0" lower="-1.0472" upper="3.14159" />
  </joint>
  <link name="left_upperarm_virtual_2" />
  <joint name="left_shoulder_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 -1 0" />
    <parent link="left_upperarm_virtual_2" />
    <child link="left_upperarm" />
    <limit effort="52" velocity="6.0" lower="-1.5708" upper="3.14159" />
  </joint>
  <link name="left_upperarm" />
  <joint name="left_elbow_Z" type="revolute">
    <origin xyz="0 -0.276 0" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_upperarm" />
    <child link="left_lowerarm_virtual" />
    <limit effort="77" velocity="19.9" lower="0" upper="2.617991667" />
  </joint>
  <link name="left_lowerarm_virtual" />
  <joint name="left_elbow_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 -1 0" />
    <parent link="left_lowerarm_virtual" />
    <child link="left_lowerarm" />
    <limit effort="15" velocity="6.0" lower="-0.349066" upper="3.14159" />
  </joint>
  <link name="left_lowerarm" />
  <joint name="left_wrist_Z" type="revolute">
    <origin xyz="0 -0.287 0" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_lowerarm" />
    <child link="left_hand_virtual" />
    <limit effort="185" velocity="25.0" lower="-1.5708" upper="1.5708" />
  </joint>
  <link name="left_hand_virtual" />
  <joint name="left_wrist_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="left_hand_virtual" />
    <child link="left_hand" />
    <limit effort="100" velocity="6.0" lower="-0.785398" upper="0.785398" />
  </joint>
  <link name="left_hand" />
  <joint name="right_clavicle_joint_X" type="revolute">
    <origin xyz="0 0.176 0" rpy="0 -0 0" />
    <axis xyz="-1 0 0" />
    <parent link="middle_thorax" />
    <child link="right_clavicle" />
    <limit effort="100" velocity="14.0" lower="-0.349066" upper="1.0472" />
  </joint>
  <link name="right_clavicle" />
  <joint name="right_shoulder_Z" type="revolute">
    <origin xyz="0.008 -0.075 0.21" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_clavicle" />
    <child link="right_upperarm_virtual" />
    <limit effort="92" velocity="17.6" lower="-3.14159" upper="3.14159" />
  </joint>
  <link name="right_upperarm_virtual" />
  <joint name="right_shoulder_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="-1 0 0" />
    <parent link="right_upperarm_virtual" />
    <child link="right_upperarm_virtual_2" />
    <limit effort="71" velocity="6.0" lower="-1.0472" upper="3.14159" />
  </joint>
  <link name="right_upperarm_virtual_2" />
  <joint name="right_shoulder_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 1 0" />
    <parent link="right_upperarm_virtual_2" />
    <child link="right_upperarm" />
    <limit effort="52" velocity="6.0" lower="-1.5708" upper="3.14159" />
  </joint>
  <link name="right_upperarm" />
  <joint name="right_elbow_Z" type="revolute">
    <origin xyz="0 -0.276 0" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_upperarm" />
    <child link="right_lowerarm_virtual" />
    <limit effort="77" velocity="19.9" lower="0" upper="2.617991667" />
  </joint>
  <link name="right_lowerarm_virtual" />
  <joint name="right_elbow_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 1 0" />
    <parent link="right_lowerarm_virtual" />
    <child link="right_lowerarm" />
    <limit effort="15" velocity="6.0" lower="-0.349066" upper="3.14159" />
  </joint>
  <link name="right_lowerarm" />
  <joint name="right_wrist_Z" type="revolute">
    <origin xyz="0 -0.287 0" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_lowerarm" />
    <child link="right_hand_virtual" />
    <limit effort="100" velocity="25.0" lower="-1.5708" upper="1.5708" />
  </joint>
  <link name="right_hand_virtual" />
  <joint name="right_wrist_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="-1 0 0" />
    <parent link="right_hand_virtual" />
    <child link="right_hand" />
    <limit effort="100" velocity="6.0" lower="-0.785398" upper="0.785398" />
  </joint>
  <link name="right_hand" />
  <joint name="right_hip_Z" type="revolute">
    <origin xyz="0.023 -0.1 0.082" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="middle_pelvis" />
    <child link="right_upperleg_virtual" />
    <limit effort="185" velocity="12.0" lower="-1.047196667" upper="3.14159" />
  </joint>
  <link name="right_upperleg_virtual" />
  <joint name="right_hip_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="-1 0 0" />
    <parent link="right_upperleg_virtual" />
    <child link="right_upperleg_virtual_2" />
    <limit effort="120" velocity="6.0" lower="-1.047196667" upper="1.570795" />
  </joint>
  <link name="right_upperleg_virtual_2" />
  <joint name="right_hip_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 1 0" />
    <parent link="right_upperleg_virtual_2" />
    <child link="right_upperleg" />
    <limit effort="60" velocity="6.0" lower="-1.570795" upper="1.047196667" />
  </joint>
  <link name="right_upperleg" />
  <joint name="right_knee_Z" type="revolute">
    <origin xyz="0 -0.439 0" rpy="0 -0 0" />
    <axis xyz="0 0 -1" />
    <parent link="right_upperleg" />
    <child link="right_lowerleg" />
    <limit effort="130" velocity="18.6" lower="0" upper="3.14159" />
  </joint>
  <link name="right_lowerleg" />
  <joint name="right_ankle_Z" type="revolute">
    <origin xyz="0 -0.44 0" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_lowerleg" />
    <child link="right_foot_virtual" />
    <limit effort="126" velocity="12.7" lower="-1.570795" upper="0.7853975" />
  </joint>
  <link name="right_foot_virtual" />
  <joint name="right_ankle_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="right_foot_virtual" />
    <child link="right_foot" />
    <limit effort="20" velocity="6.0" lower="-0.523598333" upper="0.785398" />
  </joint>
  <link name="right_foot" />
</robot>
