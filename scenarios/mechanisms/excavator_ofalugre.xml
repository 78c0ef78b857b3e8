<?xml version="1.0" encoding="UTF-8"?>
<!-- Reference mechanism 2 of docs/design/mechanisms.md (the arm, cylinders and reference of excavator_pi.xml)
     under the paper's OFALuGre as tuned on the bench (scenarios/normal_ofalugre.xml), each actuator
     with its parameters in physical units (theta in N/m and N*s/m: the bench's bounds times its
     30 kg; k3s in V/N), compensating the load p(q) that gravity puts on it through the linkage at
     the pose the three stroke sensors give (docs/mechanisms.md "The paper's controllers on a mechanism"); each
     design mass the cylinder's effective mass at the initial pose (431.1, 389.1, 30.2 kg).
     Tuned per actuator by one rule: the observer and the pressure loop scaled to its hydraulic
     frequency (the boom and the stick, about 107 and 113 rad/s; the light bucket, about 400 rad/s),
     k2s lowered from the bench's 150 1/s where the arm's coupled modes ring; then, against the bulk
     modulus the controllers do not know (docs/sweeps.md), each actuator's design-model beta_e,
     omega0, k3s and k2s by coordinate descent for the least worst Me over plants of 1.4, 2.0 and
     2.6e8 Pa, no actuator above the shipped ESOC's on this plant: boom omega0 = 500 rad/s, k3s =
     6e-4 V/N, k2s = 80 1/s, designed for 2.4e8 Pa; stick 350 rad/s, 4e-4 V/N, 80 1/s, the plant's
     2e8 Pa; bucket 1000 rad/s, 1e-3 V/N, 80 1/s, 2.4e8 Pa. Worst Me 0.039 mm over the three plants
     (0.59 designed for 2e8 Pa). The bucket is held back by its valve: its 120 Hz spool rings with
     the loop (docs/mechanisms.md).
     Then a lead on each command for the valves' lag (docs/controllers.md, <valve_lead>): tau from
     0.3, 0.45 and 0.6 ms for the least worst Me over the three plants, 0.45 ms: worst Me 0.024 mm on
     this plant (0.037 without), at most 0.037 over the three (0.039); with it the bucket's band
     limit raised to 800 rad/s (mu 0.0058 -> 0.0052 mm, below OFAC's), its loop being the fastest. -->
<scenario name="excavator_ofalugre">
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
    <controller name="OFALuGre" Ts="0.5 ms">
      <estimator type="eso" omega0="500 rad/s"/>
      <friction type="lugre" velocity="reference" r1="0" r2="0 s" z_min="-2e-5 m" z_max="2e-5 m">
        <nominal fs="300 N" fc="100 N" b1="500 s/m" b2="80 s/m" b3="900 s/m" sigma0="2.4e8 N/m"/>
      </friction>
      <adaptation type="projection">
        <theta1 min="1.05e8 N/m" max="3.15e8 N/m" initial="2.4e8 N/m" gamma="3e16"/>
        <theta2 min="1.5e4 N*s/m" max="4.5e4 N*s/m" initial="3.6e4 N*s/m" gamma="1.2e10"/>
        <theta3 min="3000 N*s/m" max="6000 N*s/m" initial="4500 N*s/m" gamma="6e4"/>
      </adaptation>
      <band_limit bandwidth="600 rad/s"/>
      <law type="arc" k1="120 1/s" k2s="80 1/s" k3s="6e-4 V/N" k2s_mass_exponent="1.5"/>
      <design_model bulk_modulus="2.4e8 Pa"/>
      <valve_lead time_constant="0.45 ms"/>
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
    <controller name="OFALuGre" Ts="0.5 ms">
      <estimator type="eso" omega0="350 rad/s"/>
      <friction type="lugre" velocity="reference" r1="0" r2="0 s" z_min="-2e-5 m" z_max="2e-5 m">
        <nominal fs="300 N" fc="100 N" b1="500 s/m" b2="80 s/m" b3="900 s/m" sigma0="2.4e8 N/m"/>
      </friction>
      <adaptation type="projection">
        <theta1 min="1.05e8 N/m" max="3.15e8 N/m" initial="2.4e8 N/m" gamma="3e16"/>
        <theta2 min="1.5e4 N*s/m" max="4.5e4 N*s/m" initial="3.6e4 N*s/m" gamma="1.2e10"/>
        <theta3 min="3000 N*s/m" max="6000 N*s/m" initial="4500 N*s/m" gamma="6e4"/>
      </adaptation>
      <band_limit bandwidth="600 rad/s"/>
      <law type="arc" k1="120 1/s" k2s="80 1/s" k3s="4e-4 V/N" k2s_mass_exponent="3"/>
      <valve_lead time_constant="0.45 ms"/>
    </controller>
  </actuator>

  <actuator name="bucket" mid_length="initial_pose" design_mass_exponent="0.5">
    <plant>
      <cylinder model="two_chamber" type="single_rod" bore="50 mm" rod="30 mm" stroke="100 mm"
                dead_volume_cap="5e-5 m3" dead_volume_rod="5e-5 m3"/>
      <supply Ps="16 MPa" Pr="0 Pa"/>
    </plant>
    <barrel link="stick" x="0.15 m" y="0.07 m" z="0 m"/>
    <rod link="bucket" x="-0.06 m" y="0.06 m" z="0 m"/>
    <controller name="OFALuGre" Ts="0.5 ms">
      <estimator type="eso" omega0="1000 rad/s"/>
      <friction type="lugre" velocity="reference" r1="0" r2="0 s" z_min="-2e-5 m" z_max="2e-5 m">
        <nominal fs="300 N" fc="100 N" b1="500 s/m" b2="80 s/m" b3="900 s/m" sigma0="2.4e8 N/m"/>
      </friction>
      <adaptation type="projection">
        <theta1 min="1.05e8 N/m" max="3.15e8 N/m" initial="2.4e8 N/m" gamma="3e16"/>
        <theta2 min="1.5e4 N*s/m" max="4.5e4 N*s/m" initial="3.6e4 N*s/m" gamma="1.2e10"/>
        <theta3 min="3000 N*s/m" max="6000 N*s/m" initial="4500 N*s/m" gamma="6e4"/>
      </adaptation>
      <band_limit bandwidth="800 rad/s"/>
      <law type="arc" k1="120 1/s" k2s="80 1/s" k3s="1e-3 V/N" k2s_mass_exponent="1.5"/>
      <design_model bulk_modulus="2.4e8 Pa"/>
      <valve_lead time_constant="0.45 ms"/>
    </controller>
  </actuator>

  <!-- A payload in the bucket, where the sweeps put one (scenarios/sweeps/excavator_payload.xml),
       weighed from the chambers' pressure transducers, pooled over the three cylinders: at rest
       at the static start, then refined along the motion (docs/mechanisms.md "A payload the
       controllers do not know, weighed"), read in steps of 0.1 kg. Each controller takes the
       estimate into its load, and its k2s times r^kappa, r the cylinder's effective mass without
       the payload over that with it: kappa 1.5, and 3 on the stick, which rang on its softest
       plants with 1.5 (docs/mechanisms.md); and the bucket's design mass, weighed at rest before
       the run, m r^-0.5 (its design_mass_exponent): 31 of the payload sweep's 32 samples. -->
  <payload_weighing link="bucket" x="0.2 m" y="-0.05 m" z="0 m" min="0 kg" max="25 kg"
                    forget_time="2 s" rest_weight="4 s" resolution="0.1 kg"/>

  <reference>
    <coordinate name="boom_joint" type="atan_sine" amplitude="10 deg" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
    <coordinate name="stick_joint" type="atan_sine" amplitude="-10 deg" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
    <coordinate name="bucket_joint" type="atan_sine" amplitude="-10 deg" frequency="1.5708 rad/s" ramp_time_constant="0.5 s"/>
  </reference>

  <simulation duration="8 s" integrator="rk3" accuracy="1e-3" output_interval="1 ms" seed="1"/>
  <!-- What `hydrosim test scenarios/` checks (docs/testing-scenarios.md): limits at about
       1.5 times this run's indexes, and every index within 5 % of its baseline. -->
  <expect baseline="../baselines/mechanisms/excavator_ofalugre.json" tolerance="5 %">
    <index name="Me_mm" max="0.037"/>   <!-- the worst actuator's -->
    <index name="boom.mu_mm" max="0.0016"/>
    <index name="saturated_fraction" max="0"/>
    <status is="ok"/>
  </expect>
</scenario>
