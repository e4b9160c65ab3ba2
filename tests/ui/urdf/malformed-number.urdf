<robot name="typo">
  <link name="base"/><link name="tip"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="tip"/>
    <origin xyz="0 0 0.3o3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
