<robot name="floating">
  <link name="base"/><link name="body"/><link name="tip"/>
  <joint name="free" type="floating"><parent link="base"/><child link="body"/></joint>
  <joint name="j1" type="revolute"><parent link="body"/><child link="tip"/><axis xyz="0 0 1"/></joint>
</robot>
