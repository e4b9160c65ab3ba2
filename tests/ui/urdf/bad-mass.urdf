<?xml version="1.0"?>
<!-- A two-legged toy whose second leg's mass is negative. -->
<robot name="bad_mass">
  <link name="body"><inertial><mass value="2.0"/><origin xyz="0 0 0"/></inertial></link>
  <link name="leg1"><inertial><mass value="0.5"/><origin xyz="0 0 -0.1"/></inertial></link>
  <link name="foot1"/>
  <link name="leg2"><inertial><mass value="-0.5"/><origin xyz="0 0 -0.1"/></inertial></link>
  <link name="foot2"/>
  <joint name="hip1" type="revolute"><parent link="body"/><child link="leg1"/><origin xyz="0 0.1 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="ankle1" type="fixed"><parent link="leg1"/><child link="foot1"/><origin xyz="0 0 -0.2"/></joint>
  <joint name="hip2" type="revolute"><parent link="body"/><child link="leg2"/><origin xyz="0 -0.1 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="ankle2" type="fixed"><parent link="leg2"/><child link="foot2"/><origin xyz="0 0 -0.2"/></joint>
</robot>
