<robot name="mimic_of_a_mimic">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/><mimic joint="j1"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="tip"/><axis xyz="0 1 0"/><mimic joint="j2" multiplier="-1"/></joint>
</robot>
