<?xml version="1.0" encoding="UTF-8"?>
<!-- An overrunning load and a fluid that takes low pressure (docs/plant.md "Entrained air"): boom_pi's
     boom and PI controller with 100 kg at its tip, driven through a cycle faster than the valve can
     feed (30 mm of stroke at 3 rad/s: the valve saturates 16 % of the time). The boom's momentum
     outruns the oil the valve lets into the cap-side chamber, whose pressure then falls towards
     zero absolute: with 0.5 % of undissolved air its modulus falls with it and the chamber bottoms
     out at 16 kPa absolute, reported in the table and in summary.json
     (chamber_pressure_min_absolute_Pa), and the run completes. With air_fraction 0, the fluid of
     every other shipped file, the same run stops at t = 0.57 s with exit 3: the chamber would go
     below vacuum. The plant is the C50/30 of ../models/c50_30.xml with the air; its other
     elements default to docs/design/plant.md's, as that file's. -->
<scenario name="boom_overrun">
  <mechanism urdf="boom.urdf">
    <gravity x="0 m/s2" y="-9.81 m/s2" z="0 m/s2"/>
    <payload link="boom" mass="100 kg" x="1.0 m" y="0 m" z="0 m"/>
    <initial_pose>
      <coordinate name="boom_joint" value="30 deg"/>
    </initial_pose>
  </mechanism>

  <actuator name="boom" mid_length="initial_pose">
    <plant>
      <cylinder model="two_chamber" type="single_rod" bore="50 mm" rod="30 mm" stroke="200 mm"
                dead_volume_cap="5e-5 m3" dead_volume_rod="5e-5 m3"/>
      <fluid bulk_modulus="2e8 Pa" air_fraction="0.005" polytropic_index="1.4"/>
      <supply Ps="16 MPa" Pr="0 Pa"/>
    </plant>
    <barrel link="world" x="0.15 m" y="-0.30 m" z="0 m"/>
    <rod link="boom" x="0.50 m" y="-0.08 m" z="0 m"/>
    <controller type="PI" Ts="0.5 ms">
      <law kp="1200 V/m" ki="20000 V/(m*s)"/>
    </controller>
  </actuator>

  <reference>
    <stroke actuator="boom" type="atan_sine" amplitude="-30 mm" frequency="3 rad/s" ramp_time_constant="0.05 s"/>
  </reference>

  <simulation duration="3 s" integrator="rk3" accuracy="1e-3" output_interval="1 ms" seed="1"/>
  <!-- What `hydrosim test scenarios/` checks: the run completes (with air_fraction 0 it does not). -->
  <expect>
    <status is="ok"/>
    <index name="Me_mm" max="12"/>
  </expect>
</scenario>
