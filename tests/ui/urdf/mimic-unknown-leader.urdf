<robot name="mimic_unknown_leader">
  <link name="base"/><link name="l1"/><link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="tip"/><axis xyz="0 0 1"/><mimic joint="j0" multiplier="2"/></joint>
</robot>
