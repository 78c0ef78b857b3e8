<?xml version="1.0"?>
<!-- The three-cylinder excavator arm of excavator.urdf with the bucket driven as real excavators
     drive it: through a four-bar linkage. SI units (m, rad, kg); planar in Ground's x-y plane, every
     joint about +z, q = 0 with the link along its parent's frame.

     Boom, stick and bucket are excavator.urdf's. Added, as a tree on the stick:
       link             parent joint                 joint position in parent   mass
       rocker           rocker_joint (stick)         (0.62, 0.06)               2 kg
       connecting_link  connecting_joint (rocker)    (0.04, 0.05) = C           1.5 kg
     URDF is a tree, so the loop is closed by the scenario (excavator_fourbar_pi.xml):
       <constraint type="ball"> connecting_link (0.089282032, -0.035358984) = bucket (-0.04, 0.08)
     The numbers close the loop exactly at the rocker and connecting joints' zero with the bucket at
     -60 deg to the stick: the connecting link's far end is the bucket's point D = (0.7, 0) +
     R(-60 deg) (-0.04, 0.08) = (0.749282032, 0.074641016) in the stick's frame, and C + (0.089282032,
     -0.035358984) is that point. The bucket cylinder's rod eye is C, on the rocker, not on the
     bucket: the linkage turns its 100 mm stroke into the bucket's motion with a moment arm of
     67 mm at the initial pose, 39 to 86 mm over bucket angles of -80 to -40 deg. -->
<robot name="excavator_fourbar">
  <link name="world"/>

  <link name="boom">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="40"/>
      <inertia ixx="0.018" ixy="0" ixz="0" iyy="3.3333333333333335" iyz="0" izz="3.3333333333333335"/>
    </inertial>
  </link>

  <link name="stick">
    <inertial>
      <origin xyz="0.35 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.009" ixy="0" ixz="0" iyy="0.8166666666666667" iyz="0" izz="0.8166666666666667"/>
    </inertial>
  </link>

  <link name="bucket">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.0045" ixy="0" ixz="0" iyy="0.075" iyz="0" izz="0.075"/>
    </inertial>
  </link>

  <!-- The bucket linkage's two links: the rocker, pinned on the stick, carries the bucket
       cylinder's rod eye at its tip C; the connecting link joins C to the bucket. Uniform bars, the
       inertia of a thin bar about z, half of it about each in-plane axis (a flat plate's limit). -->
  <link name="rocker">
    <inertial>
      <origin xyz="0.02 0.025 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="3.4166666666666666e-4" ixy="0" ixz="0" iyy="3.4166666666666666e-4" iyz="0" izz="6.833333333333333e-4"/>
    </inertial>
  </link>

  <link name="connecting_link">
    <inertial>
      <origin xyz="0.044641016 -0.017679492 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="5.763e-4" ixy="0" ixz="0" iyy="5.763e-4" iyz="0" izz="1.1526e-3"/>
    </inertial>
  </link>

  <joint name="boom_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="boom"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1e6" velocity="10"/>
  </joint>

  <joint name="stick_joint" type="revolute">
    <origin xyz="1.0 0 0" rpy="0 0 0"/>
    <parent link="boom"/>
    <child link="stick"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1e6" velocity="10"/>
  </joint>

  <joint name="bucket_joint" type="revolute">
    <origin xyz="0.7 0 0" rpy="0 0 0"/>
    <parent link="stick"/>
    <child link="bucket"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1e6" velocity="10"/>
  </joint>
  <joint name="rocker_joint" type="revolute">
    <origin xyz="0.62 0.06 0" rpy="0 0 0"/>
    <parent link="stick"/>
    <child link="rocker"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1e6" velocity="10"/>
  </joint>

  <joint name="connecting_joint" type="revolute">
    <origin xyz="0.04 0.05 0" rpy="0 0 0"/>
    <parent link="rocker"/>
    <child link="connecting_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="1e6" velocity="10"/>
  </joint>
</robot>
