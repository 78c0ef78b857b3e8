<?xml version="1.0" encoding="UTF-8"?>
<!-- A relief valve at work (docs/plant.md "A shared supply"): boom_pi's boom on a load-sensing pump
     (12 L/min, 25 bar above the highest load, no cut-off below the relief's setting) through a
     0.5 L node, with a relief valve cracking at 16 MPa (20 L/min at 17 MPa). The stroke reference,
     110 mm of atan_sine on the +-100 mm stroke, asks for more than the cylinder has
     (into_end_stop="true"), as an operator who holds the lever after the boom has reached the top:
     the rod runs into its end stop, the controller opens the valve fully, the cap-side chamber and
     with it the load signal rise to the node's pressure, and the pump strokes up until the relief
     opens: at 16.28 MPa it passes 5.5 L/min, the piston's leakage the other 6.5. At the bottom the
     same with the rod-side chamber. Between, the pump stands by 25 bar above the load and the
     relief is closed (open 31 % of the run). summary.json's "energy" shows the relief's and the
     leakage's losses beside the rods' work. The PI's integral gain is a tenth of boom_pi's, so that
     the time in the end stops does not wind it up for seconds. The plant is the C50/30 of
     ../models/c50_30.xml with boom_overrun's 0.5 % of air: the rod's rebound from the end stop
     expands the chamber the open valve drains, which oil without air would take below vacuum
     (exit 3 at t = 1.09 s with air_fraction 0). -->
<scenario name="boom_relief">
  <mechanism urdf="boom.urdf">
    <gravity x="0 m/s2" y="-9.81 m/s2" z="0 m/s2"/>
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
      <law kp="1200 V/m" ki="2000 V/(m*s)"/>
    </controller>
  </actuator>

  <circuit feeds="boom">
    <node volume="0.5 L"/>
    <pump type="load_sensing" max_flow="12 L/min" margin="25 bar" compensator_pressure="25 MPa" band="5 bar"/>
    <relief cracking_pressure="16 MPa" rated_flow="20 L/min" override="1 MPa"/>
  </circuit>

  <reference>
    <stroke actuator="boom" type="atan_sine" amplitude="110 mm" frequency="1 rad/s" ramp_time_constant="0.3 s"
            into_end_stop="true"/>
  </reference>

  <simulation duration="6.5 s" integrator="rk3" accuracy="1e-3" output_interval="1 ms" seed="1"/>
  <!-- What `hydrosim test scenarios/` checks: the run completes (with air_fraction 0 it does not). -->
  <expect>
    <status is="ok"/>
  </expect>
</scenario>
