<?xml version="1.0" encoding="UTF-8"?>
<!-- excavator_pi on one supply (docs/plant.md "A shared supply"), excavator_pump's machine on the
     older kind of pump: the three cylinders fed by one
     pressure-compensated pump (16 L/min, compensated at 16 MPa over 5 bar) through a 0.5 L node, a
     relief valve at 17.5 MPa (30 L/min at 18.5 MPa), no accumulator, instead of each its own ideal
     16 MPa. The dig cycle asks for up to 19 L/min: the pump's flow limit binds a quarter of the
     time (26.5 %), the node falls to 10.5 MPa, and the worst actuator's Me rises from excavator_pi's 0.328 to
     0.447 mm. The valves throttle the node's 16 MPa down to the loads: 17.2 of the pump's 18.5 kJ
     are lost in them, against 8.5 of 9.1 kJ on excavator_pump's load-sensing pump. timeseries.csv adds circuit.Ps, circuit.Q_pump, circuit.Q_relief, circuit.Q_valves,
     circuit.V_acc.
     The arm itself, as in excavator_pi: Reference mechanism 2 of docs/design/mechanisms.md: a three-cylinder excavator arm (boom, stick, bucket),
     each joint driven by a C50/30 single-rod cylinder at 16 MPa under its own PI controller.
     Reference: each joint 10 deg atan(sin(pi t/2))/(pi/4) about its initial angle, ramped in with
     tau = 0.5 s, the stick against the boom and the bucket with it: a 4 s dig-like cycle (boom up
     while the stick and bucket curl in, then back). -->
<scenario name="excavator_pump_compensated">
  <mechanism urdf="excavator.urdf">
    <gravity x="0 m/s2" y="-9.81 m/s2" z="0 m/s2"/>
    <initial_pose>
      <coordinate name="boom_joint" value="30 deg"/>
      <coordinate name="stick_joint" value="-100 deg"/>
      <coordinate name="bucket_joint" value="-60 deg"/>
    </initial_pose>
  </mechanism>

  <!-- The boom's cylinder is the model file's C50/30 (stroke 200 mm). -->
  <actuator name="boom" mid_length="initial_pose">
    <plant file="../models/c50_30.xml"/>
    <barrel link="world" x="0.15 m" y="-0.30 m" z="0 m"/>
    <rod link="boom" x="0.50 m" y="-0.08 m" z="0 m"/>
    <controller type="PI" Ts="0.5 ms">
      <law kp="500 V/m" ki="20000 V/(m*s)"/>
    </controller>
  </actuator>

  <!-- The stick's and the bucket's are C50/30 with shorter strokes, given inline: the plant's
       other elements default to docs/design/plant.md's valve, fluid, leakage, friction and end stops. -->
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
    <rod link="bucket" x="-0.06 m" y="0.06 m" z="0 m"/>
    <controller type="PI" Ts="0.5 ms">
      <law kp="500 V/m" ki="20000 V/(m*s)"/>
    </controller>
  </actuator>

  <circuit feeds="boom stick bucket">
    <node volume="0.5 L"/>
    <pump type="pressure_compensated" max_flow="16 L/min" compensator_pressure="16 MPa" band="5 bar"/>
    <relief cracking_pressure="17.5 MPa" rated_flow="30 L/min" override="1 MPa"/>
  </circuit>

  <reference>
    <coordinate name="boom_joint" type="atan_sine" amplitude="10 deg" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
    <coordinate name="stick_joint" type="atan_sine" amplitude="-10 deg" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
    <coordinate name="bucket_joint" type="atan_sine" amplitude="-10 deg" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
  </reference>

  <simulation duration="8 s" integrator="rk3" accuracy="1e-3" output_interval="1 ms" seed="1"/>
</scenario>
