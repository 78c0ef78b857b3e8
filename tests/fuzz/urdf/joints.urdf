<?xml version="1.0"?>
<!-- Fuzz seed: every joint type hydrosim builds (revolute, continuous, prismatic, fixed, floating,
     planar), offsets and rpy on every joint, an unnormalised axis, a joint damper. -->
<robot name="joints">
  <link name="world"/>
  <link name="l1">
    <inertial><origin xyz="0.1 0 0" rpy="0.3 -0.5 0.7"/><mass value="2.5"/>
      <inertia ixx="0.05" ixy="0.01" ixz="0" iyy="0.08" iyz="-0.005" izz="0.11"/></inertial>
  </link>
  <link name="l2">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="l3">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="l4">
    <inertial><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="l5">
    <inertial><mass value="0.5"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <link name="tip"/>
  <joint name="j1" type="revolute">
    <origin xyz="0.5 -0.2 0.3" rpy="0.1 0.2 0.3"/>
    <parent link="world"/><child link="l1"/>
    <axis xyz="0 2 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="j2" type="prismatic">
    <origin xyz="0 0.3 0.1" rpy="-0.4 0.25 1.1"/>
    <parent link="l1"/><child link="l2"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/>
    <axis xyz="-1 0 0"/>
  </joint>
  <joint name="j4" type="planar">
    <origin xyz="0 0 0.2"/>
    <parent link="l3"/><child link="l4"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j5" type="floating">
    <parent link="l4"/><child link="l5"/>
  </joint>
  <joint name="j6" type="fixed">
    <origin xyz="0.1 0 -0.05" rpy="0.7853981633974483 0 0"/>
    <parent link="l5"/><child link="tip"/>
  </joint>
</robot>
