<?xml version="1.0"?>
<!-- xarm7.urdf: see tests/corpus/SOURCES.md for the source; its joints and links are as published. -->
<robot name="UF_ROBOT">
  <material name="Black">
    <color rgba="0.0 0.0 0.0 1.0" />
  </material>
  <material name="Red">
    <color rgba="0.8 0.0 0.0 1.0" />
  </material>
  <material name="White">
    <color rgba="1.0 1.0 1.0 1.0" />
  </material>
  <material name="Silver">
    <color rgba="0.753 0.753 0.753 1.0" />
  </material>
  <link name="world" />
  <joint name="world_joint" type="fixed">
    <parent link="world" />
    <child link="link_base" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <ros2_control name="uf_robot_hardware/UFRobotSystemHardware" type="system">
    <hardware>
      <plugin>uf_robot_hardware/UFRobotSystemHardware</plugin>
      <param name="hw_ns">xarm</param>
      <param name="velocity_control">False</param>
      <param name="prefix">P</param>
      <param name="robot_ip">R</param>
      <param name="report_type">normal</param>
      <param name="dof">7</param>
      <param name="baud_checkset">True</param>
      <param name="default_gripper_baud">2000000</param>
      <param name="robot_type">xarm</param>
      <param name="add_gripper">False</param>
      <param name="add_bio_gripper">False</param>
    </hardware>
    <joint name="joint1">
      <command_interface name="position">
        <param name="min">-6.283185307179586</param>
        <param name="max">6.283185307179586</param>
      </command_interface>
      <command_interface name="velocity">
        <param name="min">-3.14</param>
        <param name="max">3.14</param>
      </command_interface>
      <state_interface name="position" />
      <state_interface name="velocity" />
    </joint>
    <joint name="joint2">
      <command_interface name="position">
        <param name="min">-2.059</param>
        <param name="max">2.0944</param>
      </command_interface>
      <command_interface name="velocity">
        <param name="min">-3.14</param>
        <param name="max">3.14</param>
      </command_interface>
      <state_interface name="position" />
      <state_interface name="velocity" />
    </joint>
    <joint name="joint3">
      <command_interface name="position">
        <param name="min">-6.283185307179586</param>
        <param name="max">6.283185307179586</param>
      </command_interface>
      <command_interface name="velocity">
        <param name="min">-3.14</param>
        <param name="max">3.14</param>
      </command_interface>
      <state_interface name="position" />
      <state_interface name="velocity" />
    </joint>
    <joint name="joint4">
      <command_interface name="position">
        <param name="min">-0.19198</param>
        <param name="max">3.927</param>
      </command_interface>
      <command_interface name="velocity">
        <param name="min">-3.14</param>
        <param name="max">3.14</param>
      </command_interface>
      <state_interface name="position" />
      <state_interface name="velocity" />
    </joint>
    <joint name="joint5">
      <command_interface name="position">
        <param name="min">-6.283185307179586</param>
        <param name="max">6.283185307179586</param>
      </command_interface>
      <command_interface name="velocity">
        <param name="min">-3.14</param>
        <param name="max">3.14</param>
      </command_interface>
      <state_interface name="position" />
      <state_interface name="velocity" />
    </joint>
    <joint name="joint6">
      <command_interface name="position">
        <param name="min">-1.69297</param>
        <param name="max">3.141592653589793</param>
      </command_interface>
      <command_interface name="velocity">
        <param name="min">-3.14</param>
        <param name="max">3.14</param>
      </command_interface>
      <state_interface name="position" />
      <state_interface name="velocity" />
    </joint>
    <joint name="joint7">
      <command_interface name="position">
        <param name="min">-6.283185307179586</param>
        <param name="max">6.283185307179586</param>
      </command_interface>
      <command_interface name="velocity">
        <param name="min">-3.14</param>
        <param name="max">3.14</param>
      </command_interface>
      <state_interface name="position" />
      <state_interface name="velocity" />
    </joint>
  </ros2_control>
  <link name="link_base" />
  <link name="link1" />
  <joint name="joint1" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.267" />
    <parent link="link_base" />
    <child link="link1" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" />
    <dynamics damping="10" friction="1" />
  </joint>
  <link name="link2" />
  <joint name="joint2" type="revolute">
    <origin rpy="-1.5708 0 0" xyz="0 0 0" />
    <parent link="link1" />
    <child link="link2" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-2.059" upper="2.0944" velocity="3.14" />
    <dynamics damping="10" friction="1" />
  </joint>
  <link name="link3" />
  <joint name="joint3" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0 -0.293 0" />
    <parent link="link2" />
    <child link="link3" />
    <axis xyz="0 0 1" />
    <limit effort="30" lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" />
    <dynamics damping="5" friction="1" />
  </joint>
  <link name="link4" />
  <joint name="joint4" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0.0525 0 0" />
    <parent link="link3" />
    <child link="link4" />
    <axis xyz="0 0 1" />
    <limit effort="30" lower="-0.19198" upper="3.927" velocity="3.14" />
    <dynamics damping="5" friction="1" />
  </joint>
  <link name="link5" />
  <joint name="joint5" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0.0775 -0.3425 0" />
    <parent link="link4" />
    <child link="link5" />
    <axis xyz="0 0 1" />
    <limit effort="30" lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" />
    <dynamics damping="5" friction="1" />
  </joint>
  <link name="link6" />
  <joint name="joint6" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0 0 0" />
    <parent link="link5" />
    <child link="link6" />
    <axis xyz="0 0 1" />
    <limit effort="20" lower="-1.69297" upper="3.141592653589793" velocity="3.14" />
    <dynamics damping="2" friction="1" />
  </joint>
  <link name="link7" />
  <joint name="joint7" type="revolute">
    <origin rpy="-1.5708 0 0" xyz="0.076 0.097 0" />
    <parent link="link6" />
    <child link="link7" />
    <axis xyz="0 0 1" />
    <limit effort="20" lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" />
    <dynamics damping="2" friction="1" />
  </joint>
  <link name="link_eef" />
  <joint name="joint_eef" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="link7" />
    <child link="link_eef" />
  </joint>
</robot>
