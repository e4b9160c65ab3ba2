<?xml version="1.0"?>
<!-- romeo_small.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="romeo">
  <joint name="NeckYaw" type="revolute">
    <parent link="torso" />
    <child link="NeckYawLink" />
    <origin rpy="0 0 0" xyz="0 0 0.0835" />
    <axis xyz="0 0 1.0" />
    <limit effort="3.662" lower="-1.5708" upper="1.5708" velocity="4.0" />
  </joint>
  <link name="NeckYawLink" />
  <joint name="NeckPitch" type="revolute">
    <parent link="NeckYawLink" />
    <child link="NeckPitchLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 1.0 0" />
    <limit effort="2.978" lower="-0.349066" upper="0.698132" velocity="2.2" />
  </joint>
  <link name="NeckPitchLink" />
  <joint name="HeadPitch" type="revolute">
    <parent link="NeckPitchLink" />
    <child link="HeadPitchLink" />
    <origin rpy="0 0 0" xyz="0 0 0.09511" />
    <axis xyz="0 1.0 0" />
    <limit effort="2.57" lower="-0.349066" upper="0.279253" velocity="1.9" />
  </joint>
  <link name="HeadPitchLink" />
  <joint name="HeadRoll" type="revolute">
    <parent link="HeadPitchLink" />
    <child link="HeadRollLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="0.9" lower="-0.349066" upper="0.349066" velocity="1.5" />
  </joint>
  <link name="HeadRollLink" />
  <joint name="gaze_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="gaze" />
    <origin rpy="0 0 0" xyz="0.11017 0 0.05426" />
  </joint>
  <link name="gaze" />
  <joint name="LHipYaw" type="revolute">
    <parent link="body" />
    <child link="LHipYawLink" />
    <origin rpy="0 0 0" xyz="0 0.096 -0.20004" />
    <axis xyz="0 0 1.0" />
    <limit effort="9.2" lower="-0.261799" upper="0.261799" velocity="0.32" />
  </joint>
  <link name="LHipYawLink" />
  <joint name="LHipRoll" type="revolute">
    <parent link="LHipYawLink" />
    <child link="LHipRollLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="46.6" lower="-0.261799" upper="0.523599" velocity="2.09" />
  </joint>
  <link name="LHipRollLink" />
  <joint name="LHipPitch" type="revolute">
    <parent link="LHipRollLink" />
    <child link="LHipPitchLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 1.0 0" />
    <limit effort="46.6" lower="-1.71042" upper="0.401426" velocity="2.09" />
  </joint>
  <link name="LHipPitchLink" />
  <joint name="LKneePitch" type="revolute">
    <parent link="LHipPitchLink" />
    <child link="LKneePitchLink" />
    <origin rpy="0 0 0" xyz="0 0 -0.32" />
    <axis xyz="0 1.0 0" />
    <limit effort="38.17" lower="0" upper="2.00713" velocity="6.0" />
  </joint>
  <link name="LKneePitchLink" />
  <joint name="LAnklePitch" type="revolute">
    <parent link="LKneePitchLink" />
    <child link="LAnklePitchLink" />
    <origin rpy="0 0 0" xyz="0 0 -0.29" />
    <axis xyz="0 1.0 0" />
    <limit effort="25.76" lower="-0.523599" upper="0.785398" velocity="2.1" />
  </joint>
  <link name="LAnklePitchLink" />
  <joint name="LAnkleRoll" type="revolute">
    <parent link="LAnklePitchLink" />
    <child link="l_ankle" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="25.76" lower="-0.349066" upper="0.349066" velocity="2.1" />
  </joint>
  <link name="l_ankle" />
  <joint name="l_sole_joint" type="fixed">
    <parent link="l_ankle" />
    <child link="l_sole" />
    <origin rpy="0 0 0" xyz="0 0 -0.0684" />
  </joint>
  <link name="l_sole" />
  <joint name="RHipYaw" type="revolute">
    <parent link="body" />
    <child link="RHipYawLink" />
    <origin rpy="0 0 0" xyz="0 -0.096 -0.20004" />
    <axis xyz="0 0 1.0" />
    <limit effort="9.2" lower="-0.261799" upper="0.261799" velocity="0.32" />
  </joint>
  <link name="RHipYawLink" />
  <joint name="RHipRoll" type="revolute">
    <parent link="RHipYawLink" />
    <child link="RHipRollLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="46.6" lower="-0.523599" upper="0.261799" velocity="2.09" />
  </joint>
  <link name="RHipRollLink" />
  <joint name="RHipPitch" type="revolute">
    <parent link="RHipRollLink" />
    <child link="RHipPitchLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 1.0 0" />
    <limit effort="46.6" lower="-1.71042" upper="0.401426" velocity="2.09" />
  </joint>
  <link name="RHipPitchLink" />
  <joint name="RKneePitch" type="revolute">
    <parent link="RHipPitchLink" />
    <child link="RKneePitchLink" />
    <origin rpy="0 0 0" xyz="0 0 -0.32" />
    <axis xyz="0 1.0 0" />
    <limit effort="38.17" lower="0" upper="2.00713" velocity="6.0" />
  </joint>
  <link name="RKneePitchLink" />
  <joint name="RAnklePitch" type="revolute">
    <parent link="RKneePitchLink" />
    <child link="RAnklePitchLink" />
    <origin rpy="0 0 0" xyz="0 0 -0.29" />
    <axis xyz="0 1.0 0" />
    <limit effort="25.76" lower="-0.523599" upper="0.785398" velocity="2.1" />
  </joint>
  <link name="RAnklePitchLink" />
  <joint name="RAnkleRoll" type="revolute">
    <parent link="RAnklePitchLink" />
    <child link="r_ankle" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="25.76" lower="-0.349066" upper="0.349066" velocity="2.1" />
  </joint>
  <link name="r_ankle" />
  <joint name="r_sole_joint" type="fixed">
    <parent link="r_ankle" />
    <child link="r_sole" />
    <origin rpy="0 0 0" xyz="0 0 -0.0684" />
  </joint>
  <link name="r_sole" />
  <link name="base_link" />
  <joint name="waist" type="fixed">
    <parent link="base_link" />
    <child link="body" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <link name="torso" />
  <joint name="TrunkYaw" type="revolute">
    <parent link="body" />
    <child link="torso" />
    <origin rpy="0 0 0" xyz="0 0 0.2" />
    <axis xyz="0 0 1.0" />
    <limit effort="80.902" lower="-0.785398" upper="0.785398" velocity="1.5" />
  </joint>
  <link name="body" />
  <joint name="LShoulderPitch" type="revolute">
    <parent link="torso" />
    <child link="LShoulderPitchLink" />
    <origin rpy="-0.158879 -0.0725189 -0.424682" xyz="0.005 0.19 0" />
    <axis xyz="0 1.0 0" />
    <limit effort="19.095" lower="-1.44478" upper="2.22041" velocity="2.2" />
  </joint>
  <link name="LShoulderPitchLink" />
  <joint name="LShoulderYaw" type="revolute">
    <parent link="LShoulderPitchLink" />
    <child link="LShoulderYawLink" />
    <origin rpy="0 0 0.430457" xyz="0 0 0" />
    <axis xyz="0 0 1.0" />
    <limit effort="9.031" lower="-0.430472" upper="1.14032" velocity="4.0" />
  </joint>
  <link name="LShoulderYawLink" />
  <joint name="LElbowRoll" type="revolute">
    <parent link="LShoulderYawLink" />
    <child link="LElbowRollLink" />
    <origin rpy="0.17452 0 0" xyz="0.205 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="7.404" lower="-2.0944" upper="2.0944" velocity="3.7" />
  </joint>
  <link name="LElbowRollLink" />
  <joint name="LElbowYaw" type="revolute">
    <parent link="LElbowRollLink" />
    <child link="LElbowYawLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1.0" />
    <limit effort="6.02" lower="-1.5708" upper="0" velocity="4.0" />
  </joint>
  <link name="LElbowYawLink" />
  <joint name="LWristRoll" type="revolute">
    <parent link="LElbowYawLink" />
    <child link="LWristRollLink" />
    <origin rpy="0 0 0" xyz="0.1823 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="2.177" lower="-3.66519" upper="0.523599" velocity="1.1" />
  </joint>
  <link name="LWristRollLink" />
  <joint name="LWristYaw" type="revolute">
    <parent link="LWristRollLink" />
    <child link="LWristYawLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1.0" />
    <limit effort="0.862" lower="-0.436332" upper="0.436332" velocity="2.26" />
  </joint>
  <link name="LWristYawLink" />
  <joint name="LWristPitch" type="revolute">
    <parent link="LWristYawLink" />
    <child link="l_wrist" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 1.0 0" />
    <limit effort="0.6" lower="-0.977384" upper="0.977384" velocity="3.75" />
  </joint>
  <link name="l_wrist" />
  <joint name="RShoulderPitch" type="revolute">
    <parent link="torso" />
    <child link="RShoulderPitchLink" />
    <origin rpy="0.158879 -0.0725189 0.424682" xyz="0.005 -0.19 0" />
    <axis xyz="0 1.0 0" />
    <limit effort="19.095" lower="-1.44478" upper="2.22041" velocity="2.2" />
  </joint>
  <link name="RShoulderPitchLink" />
  <joint name="RShoulderYaw" type="revolute">
    <parent link="RShoulderPitchLink" />
    <child link="RShoulderYawLink" />
    <origin rpy="0 0 -0.430457" xyz="0 0 0" />
    <axis xyz="0 0 1.0" />
    <limit effort="9.031" lower="-1.14032" upper="0.430472" velocity="4.0" />
  </joint>
  <link name="RShoulderYawLink" />
  <joint name="RElbowRoll" type="revolute">
    <parent link="RShoulderYawLink" />
    <child link="RElbowRollLink" />
    <origin rpy="-0.17452 0 0" xyz="0.205 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="7.404" lower="-2.0944" upper="2.0944" velocity="3.7" />
  </joint>
  <link name="RElbowRollLink" />
  <joint name="RElbowYaw" type="revolute">
    <parent link="RElbowRollLink" />
    <child link="RElbowYawLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1.0" />
    <limit effort="6.02" lower="0" upper="1.5708" velocity="4.0" />
  </joint>
  <link name="RElbowYawLink" />
  <joint name="RWristRoll" type="revolute">
    <parent link="RElbowYawLink" />
    <child link="RWristRollLink" />
    <origin rpy="0 0 0" xyz="0.1823 0 0" />
    <axis xyz="1.0 0 0" />
    <limit effort="2.177" lower="-0.523599" upper="3.66519" velocity="1.1" />
  </joint>
  <link name="RWristRollLink" />
  <joint name="RWristYaw" type="revolute">
    <parent link="RWristRollLink" />
    <child link="RWristYawLink" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 0 1.0" />
    <limit effort="0.862" lower="-0.436332" upper="0.436332" velocity="2.26" />
  </joint>
  <link name="RWristYawLink" />
  <joint name="RWristPitch" type="revolute">
    <parent link="RWristYawLink" />
    <child link="r_wrist" />
    <origin rpy="0 0 0" xyz="0 0 0" />
    <axis xyz="0 1.0 0" />
    <limit effort="0.6" lower="-0.977384" upper="0.977384" velocity="3.75" />
  </joint>
  <link name="r_wrist" />
  <link name="ImuTorsoGyrometer_frame" />
  <joint name="ImuTorsoGyrometer_joint" type="fixed">
    <parent link="body" />
    <child link="ImuTorsoGyrometer_frame" />
    <origin rpy="0 0 0" xyz="0.06185 0.0087 -0.1582" />
  </joint>
  <link name="RFsrRCenter_frame" />
  <joint name="RFsrRCenter_joint" type="fixed">
    <parent link="r_ankle" />
    <child link="RFsrRCenter_frame" />
    <origin rpy="0 0 0" xyz="-0.04 0 -0.0646" />
  </joint>
  <link name="LFsrRCenter_frame" />
  <joint name="LFsrRCenter_joint" type="fixed">
    <parent link="l_ankle" />
    <child link="LFsrRCenter_frame" />
    <origin rpy="0 0 0" xyz="-0.04 0 -0.0646" />
  </joint>
  <link name="RFsrFR_frame" />
  <joint name="RFsrFR_joint" type="fixed">
    <parent link="r_ankle" />
    <child link="RFsrFR_frame" />
    <origin rpy="0 0 0" xyz="0.13 -0.0337 -0.0646" />
  </joint>
  <link name="CameraLeftEye_frame" />
  <joint name="CameraLeftEye_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="CameraLeftEye_frame" />
    <origin rpy="0 0 0" xyz="0.11017 0.03192 0.05426" />
  </joint>
  <link name="CameraRight_frame" />
  <joint name="CameraRight_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="CameraRight_frame" />
    <origin rpy="0 0 0" xyz="0.11999 -0.04 0.09938" />
  </joint>
  <link name="ImuHeadGyrometer_frame" />
  <joint name="ImuHeadGyrometer_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="ImuHeadGyrometer_frame" />
    <origin rpy="0 0 1.57079632679" xyz="-0.01135 -0.04225 0.16011" />
  </joint>
  <link name="ImuHeadAccelerometer_frame" />
  <joint name="ImuHeadAccelerometer_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="ImuHeadAccelerometer_frame" />
    <origin rpy="0 0 1.57079632679" xyz="-0.01135 -0.04225 0.16011" />
  </joint>
  <link name="HeadTouchMiddle_frame" />
  <joint name="HeadTouchMiddle_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="HeadTouchMiddle_frame" />
    <origin rpy="0 -1.57079632679 0" xyz="0.001 0 0.1099" />
  </joint>
  <link name="CameraLeft_frame" />
  <joint name="CameraLeft_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="CameraLeft_frame" />
    <origin rpy="0 0 0" xyz="0.11999 0.04 0.09938" />
  </joint>
  <link name="RFsrCenter_frame" />
  <joint name="RFsrCenter_joint" type="fixed">
    <parent link="r_ankle" />
    <child link="RFsrCenter_frame" />
    <origin rpy="0 0 0" xyz="0.073 0.02 -0.0646" />
  </joint>
  <link name="LFsrCenter_frame" />
  <joint name="LFsrCenter_joint" type="fixed">
    <parent link="l_ankle" />
    <child link="LFsrCenter_frame" />
    <origin rpy="0 0 0" xyz="0.073 0.02 -0.0646" />
  </joint>
  <link name="CameraDepth_frame" />
  <joint name="CameraDepth_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="CameraDepth_frame" />
    <origin rpy="2.0043951 0 1.57079632679" xyz="0.1403 -0.04708 0.14655" />
  </joint>
  <link name="ImuTorsoAccelerometer_frame" />
  <joint name="ImuTorsoAccelerometer_joint" type="fixed">
    <parent link="body" />
    <child link="ImuTorsoAccelerometer_frame" />
    <origin rpy="0 0 0" xyz="0.06185 0.0087 -0.1582" />
  </joint>
  <link name="RFsrFL_frame" />
  <joint name="RFsrFL_joint" type="fixed">
    <parent link="r_ankle" />
    <child link="RFsrFL_frame" />
    <origin rpy="0 0 0" xyz="0.13 0.0337 -0.0646" />
  </joint>
  <link name="LFsrFL_frame" />
  <joint name="LFsrFL_joint" type="fixed">
    <parent link="l_ankle" />
    <child link="LFsrFL_frame" />
    <origin rpy="0 0 0" xyz="0.13 0.0337 -0.0646" />
  </joint>
  <link name="CameraRightEye_frame" />
  <joint name="CameraRightEye_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="CameraRightEye_frame" />
    <origin rpy="0 0 0" xyz="0.11017 -0.03192 0.05426" />
  </joint>
  <link name="HeadTouchFront_frame" />
  <joint name="HeadTouchFront_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="HeadTouchFront_frame" />
    <origin rpy="0 -1.186099535 0" xyz="0.0312 0 0.1014" />
  </joint>
  <link name="LFsrFR_frame" />
  <joint name="LFsrFR_joint" type="fixed">
    <parent link="l_ankle" />
    <child link="LFsrFR_frame" />
    <origin rpy="0 0 0" xyz="0.13 -0.0337 -0.0646" />
  </joint>
  <link name="HeadTouchRear_frame" />
  <joint name="HeadTouchRear_joint" type="fixed">
    <parent link="HeadRollLink" />
    <child link="HeadTouchRear_frame" />
    <origin rpy="3.14159265359 -1.333192995 3.14159265359" xyz="-0.0257 0 0.1045" />
  </joint>
  <joint name="l_gripper_joint" type="fixed">
    <parent link="l_wrist" />
    <child link="l_gripper" />
    <origin rpy="-1.57079633 0 0" xyz="0.09 0 -0.02" />
  </joint>
  <link name="l_gripper" />
  <joint name="r_gripper_joint" type="fixed">
    <parent link="r_wrist" />
    <child link="r_gripper" />
    <origin rpy="-1.57079633 0 0" xyz="0.09 0 -0.02" />
  </joint>
  <link name="r_gripper" />
</robot>
