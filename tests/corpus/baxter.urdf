<?xml version="1.0"?>
<!-- baxter.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="baxter">
  <link name="base" />
  <link name="torso" />
  <link name="left_torso_itb" />
  <link name="right_torso_itb" />
  <link name="head" />
  <link name="sonar_ring" />
  <link name="screen" />
  <link name="display" />
  <link name="head_camera_link" />
  <link name="dummyhead1" />
  <link name="collision_head_link_1" />
  <link name="collision_head_link_2" />
  <joint name="collision_head_1" type="fixed">
    <origin rpy="0 0 0" xyz="0.11 0 0.75" />
    <parent link="base" />
    <child link="collision_head_link_1" />
  </joint>
  <joint name="collision_head_2" type="fixed">
    <origin rpy="0 0 0" xyz="0.11 0 0.75" />
    <parent link="base" />
    <child link="collision_head_link_2" />
  </joint>
  <joint name="dummy" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="head" />
    <child link="dummyhead1" />
  </joint>
  <joint name="torso_t0" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="base" />
    <child link="torso" />
    <limit effort="50000" lower="-3.01" upper="3.01" velocity="10000" />
  </joint>
  <joint name="left_torso_itb_fixed" type="fixed">
    <origin rpy="-1.57079632679 3.1415 0" xyz="-0.08897 0.15593 0.389125" />
    <parent link="torso" />
    <child link="left_torso_itb" />
  </joint>
  <joint name="right_torso_itb_fixed" type="fixed">
    <origin rpy="1.57079632679 0 0" xyz="-0.08897 -0.15593 0.389125" />
    <parent link="torso" />
    <child link="right_torso_itb" />
  </joint>
  <joint name="head_pan" type="revolute">
    <origin rpy="0 0 0" xyz="0.06 0 0.686" />
    <axis xyz="0 0 1" />
    <parent link="torso" />
    <child link="head" />
    <limit effort="50000" lower="-1.3963" upper="1.3963" velocity="10000" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="head_nod" type="fixed">
    <origin rpy="1.75057 0 1.57079632679" xyz=".1227 0 0" />
    <parent link="head" />
    <child link="screen" />
  </joint>
  <joint name="head_camera_joint" type="fixed">
    <origin rpy="1.75057 0 1.57079632679" xyz="0.12839 0 0.06368" />
    <parent link="head" />
    <child link="head_camera_link" />
  </joint>
  <joint name="display_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 -0.016 0.0" />
    <parent link="screen" />
    <child link="display" />
  </joint>
  <joint name="sonar_s0" type="fixed">
    <origin rpy="0 0 0" xyz="0.0947 0 .817" />
    <axis xyz="0 0 1" />
    <parent link="torso" />
    <child link="sonar_ring" />
  </joint>
  <link name="right_arm_mount" />
  <link name="right_upper_shoulder" />
  <link name="right_lower_shoulder" />
  <link name="right_upper_elbow" />
  <link name="right_upper_elbow_visual" />
  <link name="right_lower_elbow" />
  <link name="right_upper_forearm" />
  <link name="right_upper_forearm_visual" />
  <link name="right_arm_itb" />
  <link name="right_lower_forearm" />
  <link name="right_wrist" />
  <link name="right_hand_link" />
  <link name="right_hand_camera_link" />
  <link name="right_hand_camera_axis_link" />
  <link name="right_hand_range_link" />
  <link name="right_hand_accelerometer_link" />
  <joint name="right_torso_arm_mount" type="fixed">
    <origin rpy="0 0 -0.7854" xyz="0.024645 -0.219645 0.118588" />
    <parent link="torso" />
    <child link="right_arm_mount" />
  </joint>
  <joint name="right_s0" type="revolute">
    <origin rpy="0 0 0" xyz="0.055695 0 0.011038" />
    <axis xyz="0 0 1" />
    <parent link="right_arm_mount" />
    <child link="right_upper_shoulder" />
    <limit effort="50.0" lower="-1.70167993878" upper="1.70167993878" velocity="1.5" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="right_s1" type="revolute">
    <origin rpy="-1.57079632679 0 0" xyz="0.069 0 0.27035" />
    <axis xyz="0 0 1" />
    <parent link="right_upper_shoulder" />
    <child link="right_lower_shoulder" />
    <limit effort="50.0" lower="-2.147" upper="1.047" velocity="1.5" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="right_e0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.102 0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_lower_shoulder" />
    <child link="right_upper_elbow" />
    <limit effort="50.0" lower="-3.05417993878" upper="3.05417993878" velocity="1.5" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="right_e0_fixed" type="fixed">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.107 0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_lower_shoulder" />
    <child link="right_upper_elbow_visual" />
  </joint>
  <joint name="right_e1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.069 0 0.26242" />
    <axis xyz="0 0 1" />
    <parent link="right_upper_elbow" />
    <child link="right_lower_elbow" />
    <limit effort="50.0" lower="-0.05" upper="2.618" velocity="1.5" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="right_w0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.10359 0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_lower_elbow" />
    <child link="right_upper_forearm" />
    <limit effort="15.0" lower="-3.059" upper="3.059" velocity="4.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="right_w0_fixed" type="fixed">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.088 0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_lower_elbow" />
    <child link="right_upper_forearm_visual" />
  </joint>
  <joint name="right_w0_to_itb_fixed" type="fixed">
    <origin rpy="-1.57079632679 0 1.57079632679" xyz="-0.0565 0 0.12" />
    <axis xyz="0 0 1" />
    <parent link="right_upper_forearm" />
    <child link="right_arm_itb" />
  </joint>
  <joint name="right_w1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.01 0 0.2707" />
    <axis xyz="0 0 1" />
    <parent link="right_upper_forearm" />
    <child link="right_lower_forearm" />
    <limit effort="15.0" lower="-1.57079632679" upper="2.094" velocity="4.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="right_w2" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.115975 0 0" />
    <axis xyz="0 0 1" />
    <parent link="right_lower_forearm" />
    <child link="right_wrist" />
    <limit effort="15.0" lower="-3.059" upper="3.059" velocity="4.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="right_hand_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.11355" />
    <axis xyz="0 0 1" />
    <parent link="right_wrist" />
    <child link="right_hand_link" />
  </joint>
  <joint name="right_hand_camera_joint" type="fixed">
    <origin rpy="0 0 -1.57079633" xyz="0.03825 0.012 0.015355" />
    <parent link="right_hand_link" />
    <child link="right_hand_camera_link" />
  </joint>
  <joint name="right_hand_camera_axis_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.03825 0.012 0.015355" />
    <parent link="right_hand_link" />
    <child link="right_hand_camera_axis_link" />
  </joint>
  <joint name="right_hand_range_joint" type="fixed">
    <origin rpy="0 -1.57079632679 -1.57079632679" xyz="0.032 -0.020245 0.0288" />
    <parent link="right_hand_link" />
    <child link="right_hand_range_link" />
  </joint>
  <joint name="right_hand_accelerometer_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.00198 0.000133 -0.0146" />
    <parent link="right_hand_link" />
    <child link="right_hand_accelerometer_link" />
  </joint>
  <link name="left_arm_mount" />
  <link name="left_upper_shoulder" />
  <link name="left_lower_shoulder" />
  <link name="left_upper_elbow" />
  <link name="left_upper_elbow_visual" />
  <link name="left_lower_elbow" />
  <link name="left_upper_forearm" />
  <link name="left_upper_forearm_visual" />
  <link name="left_arm_itb" />
  <link name="left_lower_forearm" />
  <link name="left_wrist" />
  <link name="left_hand_link" />
  <link name="left_hand_camera_link" />
  <link name="left_hand_camera_axis_link" />
  <link name="left_hand_range_link" />
  <link name="left_hand_accelerometer_link" />
  <joint name="left_torso_arm_mount" type="fixed">
    <origin rpy="0 0 0.7854" xyz="0.024645 0.219645 0.118588" />
    <parent link="torso" />
    <child link="left_arm_mount" />
  </joint>
  <joint name="left_s0" type="revolute">
    <origin rpy="0 0 0" xyz="0.055695 0 0.011038" />
    <axis xyz="0 0 1" />
    <parent link="left_arm_mount" />
    <child link="left_upper_shoulder" />
    <limit effort="50.0" lower="-1.70167993878" upper="1.70167993878" velocity="1.5" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="left_s1" type="revolute">
    <origin rpy="-1.57079632679 0 0" xyz="0.069 0 0.27035" />
    <axis xyz="0 0 1" />
    <parent link="left_upper_shoulder" />
    <child link="left_lower_shoulder" />
    <limit effort="50.0" lower="-2.147" upper="1.047" velocity="1.5" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="left_e0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.102 0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_lower_shoulder" />
    <child link="left_upper_elbow" />
    <limit effort="50.0" lower="-3.05417993878" upper="3.05417993878" velocity="1.5" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="left_e0_fixed" type="fixed">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.107 0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_lower_shoulder" />
    <child link="left_upper_elbow_visual" />
  </joint>
  <joint name="left_e1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.069 0 0.26242" />
    <axis xyz="0 0 1" />
    <parent link="left_upper_elbow" />
    <child link="left_lower_elbow" />
    <limit effort="50.0" lower="-0.05" upper="2.618" velocity="1.5" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="left_w0" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.10359 0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_lower_elbow" />
    <child link="left_upper_forearm" />
    <limit effort="15.0" lower="-3.059" upper="3.059" velocity="4.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="left_w0_fixed" type="fixed">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.088 0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_lower_elbow" />
    <child link="left_upper_forearm_visual" />
  </joint>
  <joint name="left_w0_to_itb_fixed" type="fixed">
    <origin rpy="-1.57079632679 0 1.57079632679" xyz="-0.0565 0 0.12" />
    <axis xyz="0 0 1" />
    <parent link="left_upper_forearm" />
    <child link="left_arm_itb" />
  </joint>
  <joint name="left_w1" type="revolute">
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0.01 0 0.2707" />
    <axis xyz="0 0 1" />
    <parent link="left_upper_forearm" />
    <child link="left_lower_forearm" />
    <limit effort="15.0" lower="-1.57079632679" upper="2.094" velocity="4.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="left_w2" type="revolute">
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.115975 0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_lower_forearm" />
    <child link="left_wrist" />
    <limit effort="15.0" lower="-3.059" upper="3.059" velocity="4.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="left_hand_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.11355" />
    <axis xyz="0 0 1" />
    <parent link="left_wrist" />
    <child link="left_hand_link" />
  </joint>
  <joint name="left_hand_camera_joint" type="fixed">
    <origin rpy="0 0 -1.57079633" xyz="0.03825 0.012 0.015355" />
    <parent link="left_hand_link" />
    <child link="left_hand_camera_link" />
  </joint>
  <joint name="left_hand_camera_axis_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.03825 0.012 0.015355" />
    <parent link="left_hand_link" />
    <child link="left_hand_camera_axis_link" />
  </joint>
  <joint name="left_hand_range_joint" type="fixed">
    <origin rpy="0 -1.57079632679 -1.57079632679" xyz="0.032 -0.020245 0.0288" />
    <parent link="left_hand_link" />
    <child link="left_hand_range_link" />
  </joint>
  <joint name="left_hand_accelerometer_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.00198 0.000133 -0.0146" />
    <parent link="left_hand_link" />
    <child link="left_hand_accelerometer_link" />
  </joint>
  <link name="pedestal" />
  <joint name="pedestal_fixed" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
    <parent link="torso" />
    <child link="pedestal" />
  </joint>
  <link name="left_gripper_base_link" />
  <link name="l_gripper_l_finger" />
  <link name="l_gripper_l_finger_tip" />
  <joint name="l_gripper_l_finger_tip_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.01725 0.1127" />
    <parent link="l_gripper_l_finger" />
    <child link="l_gripper_l_finger_tip" />
  </joint>
  <link name="l_gripper_r_finger" />
  <link name="l_gripper_r_finger_tip" />
  <joint name="l_gripper_r_finger_tip_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 -0.01725 0.1127" />
    <parent link="l_gripper_r_finger" />
    <child link="l_gripper_r_finger_tip" />
  </joint>
  <joint name="left_gripper_base_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.025" />
    <parent link="left_hand_link" />
    <child link="left_gripper_base_link" />
  </joint>
  <joint name="left_endpoint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.1327" />
    <parent link="left_gripper_base_link" />
    <child link="left_gripper" />
  </joint>
  <link name="left_gripper" />
  <joint name="l_gripper_l_finger_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0.0 -0.0015 0.02" />
    <axis xyz="0 1 0" />
    <parent link="left_gripper_base_link" />
    <child link="l_gripper_l_finger" />
    <limit effort="20.0" lower="0.0" upper="0.020833" velocity="5.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="l_gripper_r_finger_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0.0 0.0015 0.02" />
    <axis xyz="0 1 0" />
    <parent link="left_gripper_base_link" />
    <child link="l_gripper_r_finger" />
    <limit effort="20.0" lower="-0.020833" upper="0.0" velocity="5.0" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="-1.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <link name="right_gripper_base_link" />
  <link name="r_gripper_l_finger" />
  <link name="r_gripper_l_finger_tip" />
  <joint name="r_gripper_l_finger_tip_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.01725 0.1127" />
    <parent link="r_gripper_l_finger" />
    <child link="r_gripper_l_finger_tip" />
  </joint>
  <link name="r_gripper_r_finger" />
  <link name="r_gripper_r_finger_tip" />
  <joint name="r_gripper_r_finger_tip_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 -0.01725 0.1127" />
    <parent link="r_gripper_r_finger" />
    <child link="r_gripper_r_finger_tip" />
  </joint>
  <joint name="right_gripper_base_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.025" />
    <parent link="right_hand_link" />
    <child link="right_gripper_base_link" />
  </joint>
  <joint name="right_endpoint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.1327" />
    <parent link="right_gripper_base_link" />
    <child link="right_gripper" />
  </joint>
  <link name="right_gripper" />
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0.0 -0.0015 0.02" />
    <axis xyz="0 1 0" />
    <parent link="right_gripper_base_link" />
    <child link="r_gripper_l_finger" />
    <limit effort="20.0" lower="0.0" upper="0.020833" velocity="5.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <origin rpy="0 0 0" xyz="0.0 0.0015 0.02" />
    <axis xyz="0 1 0" />
    <parent link="right_gripper_base_link" />
    <child link="r_gripper_r_finger" />
    <limit effort="20.0" lower="-0.020833" upper="0.0" velocity="5.0" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="-1.0" />
    <dynamics damping="0.7" friction="0.0" />
  </joint>
</robot>
