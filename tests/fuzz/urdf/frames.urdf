<?xml version="1.0"?>
<!-- Fuzz seed: a fixed base that is not "world" with a zero mass (CAD exports write that), a
     zero-mass frame under a fixed joint, a point mass and a slender rod (the limits of a valid
     inertia), and the elements hydrosim accepts without modelling them. -->
<robot name="frames">
  <link name="base"><inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="flange"><inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="rod">
    <inertial><origin xyz="0.5 0 0"/><mass value="2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.1667" iyz="0" izz="0.1667"/></inertial>
    <visual><geometry><cylinder radius="0.01" length="1"/></geometry><material name="grey"/></visual>
    <collision><geometry><box size="1 0.02 0.02"/></geometry></collision>
  </link>
  <link name="bob">
    <inertial><origin xyz="0 -0.7 0"/><mass value="1.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="mount" type="fixed">
    <origin xyz="0 0 1" rpy="0 0 1.5707963267948966"/>
    <parent link="base"/><child link="flange"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="flange"/><child link="rod"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="100" velocity="10"/>
    <safety_controller soft_lower_limit="-0.9" soft_upper_limit="0.9" k_velocity="1"/>
    <calibration rising="0"/>
  </joint>
  <joint name="elbow" type="continuous">
    <origin xyz="1 0 0"/>
    <parent link="rod"/><child link="bob"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
</robot>
