<?xml version="1.0"?>
<!-- pr2.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="pr2">
  <material name="Blue">
    <color rgba="0.0 0.0 0.8 1.0" />
  </material>
  <material name="Green">
    <color rgba="0.0 0.8 0.0 1.0" />
  </material>
  <material name="Grey">
    <color rgba="0.7 0.7 0.7 1.0" />
  </material>
  <material name="Grey2">
    <color rgba="0.9 0.9 0.9 1.0" />
  </material>
  <material name="Red">
    <color rgba="0.8 0.0 0.0 1.0" />
  </material>
  <material name="White">
    <color rgba="1.0 1.0 1.0 1.0" />
  </material>
  <link name="base_link" />
  <link name="base_footprint" />
  <joint name="base_footprint_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.051" />
    <child link="base_link" />
    <parent link="base_footprint" />
  </joint>
  <joint name="base_laser_joint" type="fixed">
    <axis xyz="0 1 0" />
    <origin rpy="0 0 0" xyz="0.275 0.0 0.252" />
    <parent link="base_link" />
    <child link="base_laser_link" />
  </joint>
  <link name="base_laser_link" type="laser" />
  <joint name="fl_caster_rotation_joint" type="fixed">
    <axis xyz="0 0 1" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <calibration reference_position="-0.785398163397" rising="-0.785398163397" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0.2246 0.2246 0.0282" />
    <parent link="base_link" />
    <child link="fl_caster_rotation_link" />
  </joint>
  <link name="fl_caster_rotation_link" />
  <joint name="fl_caster_l_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0 0.049 0" />
    <parent link="fl_caster_rotation_link" />
    <child link="fl_caster_l_wheel_link" />
  </joint>
  <link name="fl_caster_l_wheel_link" />
  <joint name="fl_caster_r_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0 -0.049 0" />
    <parent link="fl_caster_rotation_link" />
    <child link="fl_caster_r_wheel_link" />
  </joint>
  <link name="fl_caster_r_wheel_link" />
  <joint name="fr_caster_rotation_joint" type="fixed">
    <axis xyz="0 0 1" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <calibration reference_position="-0.785398163397" rising="-0.785398163397" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0.2246 -0.2246 0.0282" />
    <parent link="base_link" />
    <child link="fr_caster_rotation_link" />
  </joint>
  <link name="fr_caster_rotation_link" />
  <joint name="fr_caster_l_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0 0.049 0" />
    <parent link="fr_caster_rotation_link" />
    <child link="fr_caster_l_wheel_link" />
  </joint>
  <link name="fr_caster_l_wheel_link" />
  <joint name="fr_caster_r_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0 -0.049 0" />
    <parent link="fr_caster_rotation_link" />
    <child link="fr_caster_r_wheel_link" />
  </joint>
  <link name="fr_caster_r_wheel_link" />
  <joint name="bl_caster_rotation_joint" type="fixed">
    <axis xyz="0 0 1" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <calibration reference_position="2.35619449019" rising="2.35619449019" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="-0.2246 0.2246 0.0282" />
    <parent link="base_link" />
    <child link="bl_caster_rotation_link" />
  </joint>
  <link name="bl_caster_rotation_link" />
  <joint name="bl_caster_l_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0 0.049 0" />
    <parent link="bl_caster_rotation_link" />
    <child link="bl_caster_l_wheel_link" />
  </joint>
  <link name="bl_caster_l_wheel_link" />
  <joint name="bl_caster_r_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0 -0.049 0" />
    <parent link="bl_caster_rotation_link" />
    <child link="bl_caster_r_wheel_link" />
  </joint>
  <link name="bl_caster_r_wheel_link" />
  <joint name="br_caster_rotation_joint" type="fixed">
    <axis xyz="0 0 1" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <calibration reference_position="2.35619449019" rising="2.35619449019" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="-0.2246 -0.2246 0.0282" />
    <parent link="base_link" />
    <child link="br_caster_rotation_link" />
  </joint>
  <link name="br_caster_rotation_link" />
  <joint name="br_caster_l_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0 0.049 0" />
    <parent link="br_caster_rotation_link" />
    <child link="br_caster_l_wheel_link" />
  </joint>
  <link name="br_caster_l_wheel_link" />
  <joint name="br_caster_r_wheel_joint" type="fixed">
    <axis xyz="0 1 0" />
    <limit effort="100" velocity="100" />
    <safety_controller k_velocity="10" />
    <dynamics damping="0.0" friction="0.0" />
    <origin rpy="0 0 0" xyz="0 -0.049 0" />
    <parent link="br_caster_rotation_link" />
    <child link="br_caster_r_wheel_link" />
  </joint>
  <link name="br_caster_r_wheel_link" />
  <joint name="torso_lift_joint" type="prismatic">
    <axis xyz="0 0 1" />
    <limit effort="10000" lower="0.0" upper="0.31" velocity="0.013" />
    <safety_controller k_position="100" k_velocity="2000000" soft_lower_limit="0.0115" soft_upper_limit="0.305" />
    <calibration falling="0.00536" reference_position="0.00536" />
    <dynamics damping="20000.0" />
    <origin rpy="0 0 0" xyz="-0.05 0 0.739675" />
    <parent link="base_link" />
    <child link="torso_lift_link" />
  </joint>
  <link name="torso_lift_link" />
  <joint name="imu_joint" type="fixed">
    <axis xyz="0 1 0" />
    <origin rpy="0 3.14159265359 0" xyz="-0.02977 -0.1497 0.164" />
    <parent link="torso_lift_link" />
    <child link="imu_link" />
  </joint>
  <link name="imu_link" />
  <joint name="head_pan_joint" type="revolute">
    <axis xyz="0 0 1" />
    <limit effort="2.645" lower="-3.007" upper="3.007" velocity="6" />
    <safety_controller k_position="100" k_velocity="1.5" soft_lower_limit="-2.857" soft_upper_limit="2.857" />
    <calibration reference_position="0.0" rising="0.0" />
    <dynamics damping="1.0" />
    <origin rpy="0.0 0.0 0.0" xyz="-0.01707 0.0 0.38145" />
    <parent link="torso_lift_link" />
    <child link="head_pan_link" />
  </joint>
  <link name="head_pan_link" />
  <joint name="head_tilt_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="15" lower="-0.471238" upper="1.39626" velocity="5" />
    <safety_controller k_position="100" k_velocity="1.5" soft_lower_limit="-0.3712" soft_upper_limit="1.29626" />
    <calibration falling="0.0" reference_position="0.0" />
    <dynamics damping="1.0" />
    <origin rpy="0 0 0" xyz="0.068 0 0" />
    <parent link="head_pan_link" />
    <child link="head_tilt_link" />
  </joint>
  <link name="head_tilt_link" />
  <joint name="head_plate_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0232 0 0.0645" />
    <parent link="head_tilt_link" />
    <child link="head_plate_frame" />
  </joint>
  <link name="head_plate_frame" />
  <joint name="sensor_mount_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.0 0.0" />
    <parent link="head_plate_frame" />
    <child link="sensor_mount_link" />
  </joint>
  <link name="sensor_mount_link" />
  <joint name="high_def_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 -0.109 0.035" />
    <parent link="sensor_mount_link" />
    <child link="high_def_frame" />
  </joint>
  <link name="high_def_frame" />
  <joint name="high_def_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0.0            0.0         0.0" />
    <parent link="high_def_frame" />
    <child link="high_def_optical_frame" />
  </joint>
  <link name="high_def_optical_frame" />
  <joint name="double_stereo_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.0 0.0 0.003" />
    <parent link="sensor_mount_link" />
    <child link="double_stereo_link" />
  </joint>
  <link name="double_stereo_link" />
  <joint name="wide_stereo_frame_joint" type="fixed">
    <origin rpy="0.0   0.0   0.0" xyz="0.0 0.03 0.0305" />
    <parent link="double_stereo_link" />
    <child link="wide_stereo_link" />
  </joint>
  <link name="wide_stereo_link" />
  <joint name="wide_stereo_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="wide_stereo_link" />
    <child link="wide_stereo_optical_frame" />
  </joint>
  <link name="wide_stereo_optical_frame" type="camera" />
  <joint name="wide_stereo_gazebo_l_stereo_camera_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="wide_stereo_link" />
    <child link="wide_stereo_gazebo_l_stereo_camera_frame" />
  </joint>
  <link name="wide_stereo_gazebo_l_stereo_camera_frame" />
  <joint name="wide_stereo_gazebo_l_stereo_camera_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="wide_stereo_gazebo_l_stereo_camera_frame" />
    <child link="wide_stereo_gazebo_l_stereo_camera_optical_frame" />
  </joint>
  <link name="wide_stereo_gazebo_l_stereo_camera_optical_frame" />
  <joint name="wide_stereo_gazebo_r_stereo_camera_frame_joint" type="fixed">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 -0.09 0.0" />
    <parent link="wide_stereo_gazebo_l_stereo_camera_frame" />
    <child link="wide_stereo_gazebo_r_stereo_camera_frame" />
  </joint>
  <link name="wide_stereo_gazebo_r_stereo_camera_frame" />
  <joint name="wide_stereo_gazebo_r_stereo_camera_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="wide_stereo_gazebo_r_stereo_camera_frame" />
    <child link="wide_stereo_gazebo_r_stereo_camera_optical_frame" />
  </joint>
  <link name="wide_stereo_gazebo_r_stereo_camera_optical_frame" />
  <joint name="narrow_stereo_frame_joint" type="fixed">
    <origin rpy="0.0   0.0   0.0" xyz="0.0 0.06 0.0305" />
    <parent link="double_stereo_link" />
    <child link="narrow_stereo_link" />
  </joint>
  <link name="narrow_stereo_link" />
  <joint name="narrow_stereo_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="narrow_stereo_link" />
    <child link="narrow_stereo_optical_frame" />
  </joint>
  <link name="narrow_stereo_optical_frame" type="camera" />
  <joint name="narrow_stereo_gazebo_l_stereo_camera_frame_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="narrow_stereo_link" />
    <child link="narrow_stereo_gazebo_l_stereo_camera_frame" />
  </joint>
  <link name="narrow_stereo_gazebo_l_stereo_camera_frame" />
  <joint name="narrow_stereo_gazebo_l_stereo_camera_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="narrow_stereo_gazebo_l_stereo_camera_frame" />
    <child link="narrow_stereo_gazebo_l_stereo_camera_optical_frame" />
  </joint>
  <link name="narrow_stereo_gazebo_l_stereo_camera_optical_frame" />
  <joint name="narrow_stereo_gazebo_r_stereo_camera_frame_joint" type="fixed">
    <origin rpy="0.0 0.0 0.0" xyz="0.0 -0.09 0.0" />
    <parent link="narrow_stereo_gazebo_l_stereo_camera_frame" />
    <child link="narrow_stereo_gazebo_r_stereo_camera_frame" />
  </joint>
  <link name="narrow_stereo_gazebo_r_stereo_camera_frame" />
  <joint name="narrow_stereo_gazebo_r_stereo_camera_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="narrow_stereo_gazebo_r_stereo_camera_frame" />
    <child link="narrow_stereo_gazebo_r_stereo_camera_optical_frame" />
  </joint>
  <link name="narrow_stereo_gazebo_r_stereo_camera_optical_frame" />
  <joint name="laser_tilt_mount_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="0.65" lower="-0.7854" upper="1.48353" velocity="10.0" />
    <safety_controller k_position="100" k_velocity="0.05" soft_lower_limit="-0.7354" soft_upper_limit="1.43353" />
    <calibration falling="0.0" reference_position="0.0" />
    <dynamics damping="0.008" />
    <origin rpy="0 0 0" xyz="0.09893 0 0.227" />
    <parent link="torso_lift_link" />
    <child link="laser_tilt_mount_link" />
  </joint>
  <link name="laser_tilt_mount_link" />
  <joint name="laser_tilt_joint" type="fixed">
    <axis xyz="0 1 0" />
    <origin rpy="0 0 0" xyz="0 0 0.03" />
    <parent link="laser_tilt_mount_link" />
    <child link="laser_tilt_link" />
  </joint>
  <link name="laser_tilt_link" type="laser" />
  <joint name="r_shoulder_pan_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.0 -0.188 0.0" />
    <parent link="torso_lift_link" />
    <child link="r_shoulder_pan_link" />
    <limit effort="30" lower="-2.2853981634" upper="0.714601836603" velocity="2.088" />
    <dynamics damping="10.0" />
    <safety_controller k_position="100" k_velocity="10" soft_lower_limit="-2.1353981634" soft_upper_limit="0.564601836603" />
    <calibration reference_position="-0.785398163397" rising="-0.785398163397" />
  </joint>
  <link name="r_shoulder_pan_link" />
  <joint name="r_shoulder_lift_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="30" lower="-0.5236" upper="1.3963" velocity="2.082" />
    <safety_controller k_position="100" k_velocity="10" soft_lower_limit="-0.3536" soft_upper_limit="1.2963" />
    <calibration falling="0.0" reference_position="0.0" />
    <dynamics damping="10.0" />
    <origin rpy="0 0 0" xyz="0.1 0 0" />
    <parent link="r_shoulder_pan_link" />
    <child link="r_shoulder_lift_link" />
  </joint>
  <link name="r_shoulder_lift_link" />
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <axis xyz="1 0 0" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_shoulder_lift_link" />
    <child link="r_upper_arm_roll_link" />
    <limit effort="30" lower="-3.9" upper="0.8" velocity="3.27" />
    <safety_controller k_position="100" k_velocity="2" soft_lower_limit="-3.75" soft_upper_limit="0.65" />
    <calibration reference_position="-1.57079632679" rising="-1.57079632679" />
    <dynamics damping="0.1" />
  </joint>
  <link name="r_upper_arm_roll_link" />
  <joint name="r_upper_arm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_upper_arm_roll_link" />
    <child link="r_upper_arm_link" />
  </joint>
  <link name="r_upper_arm_link" />
  <joint name="r_forearm_roll_joint" type="continuous">
    <axis xyz="1 0 0" />
    <limit effort="30" velocity="3.6" />
    <safety_controller k_velocity="1" />
    <calibration reference_position="0.0" rising="0.0" />
    <dynamics damping="0.1" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_elbow_flex_link" />
    <child link="r_forearm_roll_link" />
  </joint>
  <link name="r_forearm_roll_link" />
  <joint name="r_elbow_flex_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="30" lower="-2.3213" upper="0.00" velocity="3.3" />
    <safety_controller k_position="100" k_velocity="3" soft_lower_limit="-2.1213" soft_upper_limit="-0.15" />
    <calibration falling="-1.1606" reference_position="-1.1606" />
    <dynamics damping="1.0" />
    <origin rpy="0 0 0" xyz="0.4 0 0" />
    <parent link="r_upper_arm_link" />
    <child link="r_elbow_flex_link" />
  </joint>
  <link name="r_elbow_flex_link" />
  <joint name="r_forearm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_forearm_roll_link" />
    <child link="r_forearm_link" />
  </joint>
  <link name="r_forearm_link" />
  <joint name="r_wrist_flex_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="10" lower="-2.094" upper="0.0" velocity="3.078" />
    <safety_controller k_position="20" k_velocity="4" soft_lower_limit="-1.994" soft_upper_limit="-0.1" />
    <dynamics damping="0.1" />
    <calibration falling="-0.5410521" reference_position="-0.5410521" />
    <origin rpy="0 0 0" xyz="0.321 0 0" />
    <parent link="r_forearm_link" />
    <child link="r_wrist_flex_link" />
  </joint>
  <link name="r_wrist_flex_link" />
  <joint name="r_wrist_roll_joint" type="continuous">
    <axis xyz="1 0 0" />
    <limit effort="10" velocity="3.6" />
    <safety_controller k_velocity="2" />
    <dynamics damping="0.1" />
    <calibration reference_position="-1.57079632679" rising="-1.57079632679" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_wrist_flex_link" />
    <child link="r_wrist_roll_link" />
  </joint>
  <link name="r_wrist_roll_link" />
  <joint name="r_gripper_palm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_wrist_roll_link" />
    <child link="r_gripper_palm_link" />
  </joint>
  <link name="r_gripper_palm_link" />
  <joint name="r_gripper_led_joint" type="fixed">
    <origin xyz="0.0513 0.0 .0244" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_led_frame" />
  </joint>
  <link name="r_gripper_led_frame" />
  <joint name="r_gripper_motor_accelerometer_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_motor_accelerometer_link" />
  </joint>
  <link name="r_gripper_motor_accelerometer_link" />
  <joint name="r_gripper_tool_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.18 0 0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_tool_frame" />
  </joint>
  <link name="r_gripper_tool_frame" />
  <joint name="r_gripper_l_finger_joint" type="revolute">
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <dynamics damping="0.2" />
    <origin rpy="0 0 0" xyz="0.07691 0.01 0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_l_finger_link" />
  </joint>
  <link name="r_gripper_l_finger_link" />
  <joint name="r_gripper_r_finger_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.07691 -0.01 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <dynamics damping="0.2" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_r_finger_link" />
  </joint>
  <link name="r_gripper_r_finger_link" />
  <joint name="r_gripper_l_parallel_root_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.05891 0.031 0" />
    <dynamics damping="0.2" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_l_parallel_link" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
  </joint>
  <joint name="r_gripper_r_parallel_root_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.05891 -0.031 0" />
    <dynamics damping="0.2" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="-1" offset="0" />
    <parent link="r_gripper_palm_link" />
    <child link="r_gripper_r_parallel_link" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
  </joint>
  <link name="r_gripper_l_parallel_link" />
  <link name="r_gripper_r_parallel_link" />
  <joint name="r_gripper_l_finger_tip_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.09137 0.00495 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <dynamics damping="0.01" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="r_gripper_l_finger_link" />
    <child link="r_gripper_l_finger_tip_link" />
  </joint>
  <link name="r_gripper_l_finger_tip_link" />
  <joint name="r_gripper_r_finger_tip_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.09137 -0.00495 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <dynamics damping="0.01" />
    <mimic joint="r_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="r_gripper_r_finger_link" />
    <child link="r_gripper_r_finger_tip_link" />
  </joint>
  <link name="r_gripper_r_finger_tip_link" />
  <joint name="r_gripper_joint" type="fixed">
    <parent link="r_gripper_r_finger_tip_link" />
    <child link="r_gripper_l_finger_tip_frame" />
    <axis xyz="0 1 0" />
    <dynamics damping="100.0" />
    <limit effort="1000.0" lower="0.0" upper="0.09" velocity="0.2" />
    <safety_controller k_position="20.0" k_velocity="5000.0" soft_lower_limit="-0.01" soft_upper_limit="0.088" />
  </joint>
  <link name="r_gripper_l_finger_tip_frame" />
  <joint name="l_shoulder_pan_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.0 0.188 0.0" />
    <parent link="torso_lift_link" />
    <child link="l_shoulder_pan_link" />
    <limit effort="30" lower="-0.714601836603" upper="2.2853981634" velocity="2.088" />
    <dynamics damping="10.0" />
    <safety_controller k_position="100" k_velocity="10" soft_lower_limit="-0.564601836603" soft_upper_limit="2.1353981634" />
    <calibration reference_position="0.785398163397" rising="0.785398163397" />
  </joint>
  <link name="l_shoulder_pan_link" />
  <joint name="l_shoulder_lift_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="30" lower="-0.5236" upper="1.3963" velocity="2.082" />
    <safety_controller k_position="100" k_velocity="10" soft_lower_limit="-0.3536" soft_upper_limit="1.2963" />
    <calibration falling="0.0" reference_position="0.0" />
    <dynamics damping="10.0" />
    <origin rpy="0 0 0" xyz="0.1 0 0" />
    <parent link="l_shoulder_pan_link" />
    <child link="l_shoulder_lift_link" />
  </joint>
  <link name="l_shoulder_lift_link" />
  <joint name="l_upper_arm_roll_joint" type="revolute">
    <axis xyz="1 0 0" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_shoulder_lift_link" />
    <child link="l_upper_arm_roll_link" />
    <limit effort="30" lower="-0.8" upper="3.9" velocity="3.27" />
    <safety_controller k_position="100" k_velocity="2" soft_lower_limit="-0.65" soft_upper_limit="3.75" />
    <calibration reference_position="1.57079632679" rising="1.57079632679" />
    <dynamics damping="0.1" />
  </joint>
  <link name="l_upper_arm_roll_link" />
  <joint name="l_upper_arm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_upper_arm_roll_link" />
    <child link="l_upper_arm_link" />
  </joint>
  <link name="l_upper_arm_link" />
  <joint name="l_forearm_roll_joint" type="continuous">
    <axis xyz="1 0 0" />
    <limit effort="30" velocity="3.6" />
    <safety_controller k_velocity="1" />
    <calibration reference_position="0.0" rising="0.0" />
    <dynamics damping="0.1" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_elbow_flex_link" />
    <child link="l_forearm_roll_link" />
  </joint>
  <link name="l_forearm_roll_link" />
  <joint name="l_elbow_flex_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="30" lower="-2.3213" upper="0.00" velocity="3.3" />
    <safety_controller k_position="100" k_velocity="3" soft_lower_limit="-2.1213" soft_upper_limit="-0.15" />
    <calibration falling="-1.1606" reference_position="-1.1606" />
    <dynamics damping="1.0" />
    <origin rpy="0 0 0" xyz="0.4 0 0" />
    <parent link="l_upper_arm_link" />
    <child link="l_elbow_flex_link" />
  </joint>
  <link name="l_elbow_flex_link" />
  <joint name="l_forearm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_forearm_roll_link" />
    <child link="l_forearm_link" />
  </joint>
  <link name="l_forearm_link" />
  <joint name="l_wrist_flex_joint" type="revolute">
    <axis xyz="0 1 0" />
    <limit effort="10" lower="-2.094" upper="0.0" velocity="3.078" />
    <safety_controller k_position="20" k_velocity="4" soft_lower_limit="-1.994" soft_upper_limit="-0.1" />
    <dynamics damping="0.1" />
    <calibration falling="-0.5410521" reference_position="-0.5410521" />
    <origin rpy="0 0 0" xyz="0.321 0 0" />
    <parent link="l_forearm_link" />
    <child link="l_wrist_flex_link" />
  </joint>
  <link name="l_wrist_flex_link" />
  <joint name="l_wrist_roll_joint" type="continuous">
    <axis xyz="1 0 0" />
    <limit effort="10" velocity="3.6" />
    <safety_controller k_velocity="2" />
    <dynamics damping="0.1" />
    <calibration reference_position="-1.57079632679" rising="-1.57079632679" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_wrist_flex_link" />
    <child link="l_wrist_roll_link" />
  </joint>
  <link name="l_wrist_roll_link" />
  <joint name="l_gripper_palm_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_wrist_roll_link" />
    <child link="l_gripper_palm_link" />
  </joint>
  <link name="l_gripper_palm_link" />
  <joint name="l_gripper_led_joint" type="fixed">
    <origin xyz="0.0513 0.0 .0244" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_led_frame" />
  </joint>
  <link name="l_gripper_led_frame" />
  <joint name="l_gripper_motor_accelerometer_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_motor_accelerometer_link" />
  </joint>
  <link name="l_gripper_motor_accelerometer_link" />
  <joint name="l_gripper_tool_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.18 0 0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_tool_frame" />
  </joint>
  <link name="l_gripper_tool_frame" />
  <joint name="l_gripper_l_finger_joint" type="revolute">
    <axis xyz="0 0 1" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <dynamics damping="0.2" />
    <origin rpy="0 0 0" xyz="0.07691 0.01 0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_l_finger_link" />
  </joint>
  <link name="l_gripper_l_finger_link" />
  <joint name="l_gripper_r_finger_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.07691 -0.01 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <dynamics damping="0.2" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_r_finger_link" />
  </joint>
  <link name="l_gripper_r_finger_link" />
  <joint name="l_gripper_l_parallel_root_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.05891 0.031 0" />
    <dynamics damping="0.2" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_l_parallel_link" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
  </joint>
  <joint name="l_gripper_r_parallel_root_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.05891 -0.031 0" />
    <dynamics damping="0.2" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="-1" offset="0" />
    <parent link="l_gripper_palm_link" />
    <child link="l_gripper_r_parallel_link" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
  </joint>
  <link name="l_gripper_l_parallel_link" />
  <link name="l_gripper_r_parallel_link" />
  <joint name="l_gripper_l_finger_tip_joint" type="revolute">
    <axis xyz="0 0 -1" />
    <origin rpy="0 0 0" xyz="0.09137 0.00495 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <dynamics damping="0.01" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="l_gripper_l_finger_link" />
    <child link="l_gripper_l_finger_tip_link" />
  </joint>
  <link name="l_gripper_l_finger_tip_link" />
  <joint name="l_gripper_r_finger_tip_joint" type="revolute">
    <axis xyz="0 0 1" />
    <origin rpy="0 0 0" xyz="0.09137 -0.00495 0" />
    <limit effort="1000.0" lower="0.0" upper="0.548" velocity="0.5" />
    <dynamics damping="0.01" />
    <mimic joint="l_gripper_l_finger_joint" multiplier="1" offset="0" />
    <parent link="l_gripper_r_finger_link" />
    <child link="l_gripper_r_finger_tip_link" />
  </joint>
  <link name="l_gripper_r_finger_tip_link" />
  <joint name="l_gripper_joint" type="fixed">
    <parent link="l_gripper_r_finger_tip_link" />
    <child link="l_gripper_l_finger_tip_frame" />
    <axis xyz="0 1 0" />
    <dynamics damping="100.0" />
    <limit effort="1000.0" lower="0.0" upper="0.09" velocity="0.2" />
    <safety_controller k_position="20.0" k_velocity="5000.0" soft_lower_limit="-0.01" soft_upper_limit="0.088" />
  </joint>
  <link name="l_gripper_l_finger_tip_frame" />
  <joint name="l_forearm_cam_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 -0.562868683768 0" xyz=".135 0 .044" />
    <parent link="l_forearm_roll_link" />
    <child link="l_forearm_cam_frame" />
  </joint>
  <link name="l_forearm_cam_frame" />
  <joint name="l_forearm_cam_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="l_forearm_cam_frame" />
    <child link="l_forearm_cam_optical_frame" />
  </joint>
  <link name="l_forearm_cam_optical_frame" />
  <joint name="r_forearm_cam_frame_joint" type="fixed">
    <origin rpy="1.57079632679 -0.562868683768 0" xyz=".135 0 .044" />
    <parent link="r_forearm_roll_link" />
    <child link="r_forearm_cam_frame" />
  </joint>
  <link name="r_forearm_cam_frame" />
  <joint name="r_forearm_cam_optical_frame_joint" type="fixed">
    <origin rpy="-1.57079632679 0.0 -1.57079632679" xyz="0 0 0" />
    <parent link="r_forearm_cam_frame" />
    <child link="r_forearm_cam_optical_frame" />
  </joint>
  <link name="r_forearm_cam_optical_frame" />
</robot>
