<?xml version="1.0" encoding="UTF-8"?>
<!-- A closed-loop machine (docs/mechanisms.md "Closed loops"): excavator_pi's arm with its bucket
     driven through a four-bar linkage (excavator_fourbar.urdf), closed by a <constraint>. Five joints,
     one loop (two equations in the plane; the ball's third is redundant): three degrees of freedom,
     three cylinders. The cylinders are excavator_pi's, under the same PI gains; the bucket's rod eye
     is on the rocker. The boom, stick and bucket angles hold; the rocker's and the connecting link's
     are assembled from a guess (here their exact values). Each cylinder follows a stroke of its own,
     since constraints couple the coordinates: a 4 s atan-sine dig cycle about its initial stroke. -->
<scenario name="excavator_fourbar_pi">
  <mechanism urdf="excavator_fourbar.urdf">
    <gravity x="0 m/s2" y="-9.81 m/s2" z="0 m/s2"/>
    <initial_pose>
      <coordinate name="boom_joint" value="30 deg"/>
      <coordinate name="stick_joint" value="-100 deg"/>
      <coordinate name="bucket_joint" value="-60 deg"/>
      <coordinate name="rocker_joint" guess="0 deg"/>
      <coordinate name="connecting_joint" guess="0 deg"/>
    </initial_pose>
    <constraint name="bucket_linkage" type="ball">
      <on link="connecting_link" x="0.089282032 m" y="-0.035358984 m" z="0 m"/>
      <on link="bucket" x="-0.04 m" y="0.08 m" z="0 m"/>
    </constraint>
  </mechanism>

  <actuator name="boom" mid_length="initial_pose">
    <plant file="../models/c50_30.xml"/>
    <barrel link="world" x="0.15 m" y="-0.30 m" z="0 m"/>
    <rod link="boom" x="0.50 m" y="-0.08 m" z="0 m"/>
    <controller type="PI" Ts="0.5 ms">
      <law kp="500 V/m" ki="20000 V/(m*s)"/>
    </controller>
  </actuator>

  <actuator name="stick" mid_length="initial_pose">
    <plant>
      <cylinder model="two_chamber" type="single_rod" bore="50 mm" rod="30 mm" stroke="120 mm"
                dead_volume_cap="5e-5 m3" dead_volume_rod="5e-5 m3"/>
      <supply Ps="16 MPa" Pr="0 Pa"/>
    </plant>
    <barrel link="boom" x="0.45 m" y="0.10 m" z="0 m"/>
    <rod link="stick" x="-0.15 m" y="0.10 m" z="0 m"/>
    <controller type="PI" Ts="0.5 ms">
      <law kp="500 V/m" ki="20000 V/(m*s)"/>
    </controller>
  </actuator>

  <actuator name="bucket" mid_length="initial_pose">
    <plant>
      <cylinder model="two_chamber" type="single_rod" bore="50 mm" rod="30 mm" stroke="100 mm"
                dead_volume_cap="5e-5 m3" dead_volume_rod="5e-5 m3"/>
      <supply Ps="16 MPa" Pr="0 Pa"/>
    </plant>
    <barrel link="stick" x="0.15 m" y="0.07 m" z="0 m"/>
    <rod link="rocker" x="0.04 m" y="0.05 m" z="0 m"/>
    <controller type="PI" Ts="0.5 ms">
      <law kp="500 V/m" ki="20000 V/(m*s)"/>
    </controller>
  </actuator>

  <reference>
    <stroke actuator="boom" type="atan_sine" amplitude="15 mm" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
    <stroke actuator="stick" type="atan_sine" amplitude="10 mm" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
    <stroke actuator="bucket" type="atan_sine" amplitude="8 mm" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
  </reference>

  <simulation duration="8 s" integrator="rk3" accuracy="1e-3" output_interval="1 ms" seed="1"/>
  <!-- What `hydrosim test scenarios/` checks (docs/testing-scenarios.md): limits at about
       1.5 times this run's indexes, and every index within 5 % of its baseline. -->
  <expect baseline="../baselines/mechanisms/excavator_fourbar_pi.json" tolerance="5 %">
    <index name="Me_mm" max="0.18"/>   <!-- the worst actuator's -->
    <index name="boom.mu_mm" max="0.1"/>
    <index name="saturated_fraction" max="0"/>
    <status is="ok"/>
  </expect>
</scenario>
