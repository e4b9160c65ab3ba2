<?xml version="1.0"?>
<!-- A made-up arm exercising what the Panda and the UR5 do not: axes along -z, x, -x, y and
     -y (and the URDF default, x), a prismatic joint, origins with every rpy component, a
     constant angle that is not a quarter turn, and fixed joints in the middle. -->
<robot name="axes">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l2b"/><link name="l3"/>
  <link name="l4"/><link name="l5"/><link name="l6"/><link name="tip"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 0.3"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.05 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="j2_fixed" type="fixed">
    <parent link="l2"/><child link="l2b"/>
    <origin xyz="0.3 0 0" rpy="0.2 -0.4 0.1"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="l2b"/><child link="l3"/>
    <origin xyz="0 0 0.05" rpy="0 3.141592653589793 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j4" type="continuous">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0.02 -0.03 0.25" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 0.1" rpy="0 -1.5707963267948966 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="j6" type="revolute">
    <parent link="l5"/><child link="l6"/>
    <origin xyz="0.07 0 0" rpy="0 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="l6"/><child link="tip"/>
    <origin xyz="0 0.04 0.05" rpy="0 0 1.5707963267948966"/>
  </joint>
</robot>
