<?xml version="1.0"?>
<!-- A fuzz seed: a <mimic> chain (one follower of a follower, a negative multiplier and an offset)
     and <dynamics friction> on revolute and prismatic joints, beside damping. -->
<robot name="coupled">
  <link name="world"/>
  <link name="a"><inertial><origin xyz="0.3 0 0"/><mass value="1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
  <link name="b"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="c"><inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="ja" type="revolute">
    <parent link="world"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>
  <joint name="jb" type="continuous">
    <origin xyz="1 0 0"/><parent link="world"/><child link="b"/><axis xyz="0 0 1"/>
    <mimic joint="ja" multiplier="-0.5" offset="0.2"/>
  </joint>
  <joint name="jc" type="prismatic">
    <origin xyz="0.4 0 0"/><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.1" effort="1" velocity="1"/>
    <dynamics friction="2"/>
    <mimic joint="jb" multiplier="0.1"/>
  </joint>
</robot>
