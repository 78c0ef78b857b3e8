<?xml version="1.0"?>
<!-- Fuzz seed: what hydrosim refuses, for the paths of its messages: a mimic joint and a joint
     friction. -->
<robot name="refused">
  <link name="world"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="left" type="prismatic">
    <parent link="world"/><child link="a"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.1"/>
    <dynamics damping="1" friction="2"/>
  </joint>
  <joint name="right" type="prismatic">
    <parent link="world"/><child link="b"/><axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.1"/>
    <mimic joint="left" multiplier="1" offset="0"/>
  </joint>
</robot>
