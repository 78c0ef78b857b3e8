<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's normal trajectory (Sect. 4) for `hydrosim compare normal`. -->
<scenario name="normal_ofalugre">
  <plant file="models/bench_default.xml"/>
  <trajectory type="atan_sine" amplitude="10 mm" frequency="3.14 rad/s" ramp_time_constant="1 s"/>
  <!-- A composition of its own, not the paper's (docs/controllers.md): the ARC law on the ESOC's
       extended state observer at 700 rad/s, the LuGre friction evaluated on the reference velocity
       (r1 = r2 = 0) and band-limited to 600 rad/s, k1 = 120, k2s = 150 1/s, k3s = 0.022 V*s2/m
       (170 rad/s through g). theta1 (the bristle stiffness per unit mass) adapts at Gamma1 = 1e15
       within [3.5e6, 1.05e7] 1/s2, sigma0 = 2.4e8 N/m +-30 % over 30-45 kg: its regressor z1 is about
       1e-6 m, so the paper's Gamma1 = 2e7 leaves theta1 where it starts (docs/sweeps.md). theta2,
       theta3 as the paper. The paper's composition with its gains: paper_gains/normal_ofalugre.xml.
       Two additions for what the design model does not know (docs/sweeps.md): the leakage and the
       valve's flow gain identified from the ESO's x4 and fed back into its model and the law
       (<identify>: Ct within 2e-12 to 3e-11 m3/(s*Pa), the flow gain within 0.8 to 1.2 of the
       design's, least squares forgetting over 2 s), and a lead of 0.3 ms on the command for the
       valve's lag (<valve_lead>). On this plant Me 11.4 -> 8.2 um and mu 1.40 -> 1.28 um (normal
       trajectory); best of the four in uncertainty_normal.xml's samples 59 of 64 (44 without). -->
  <controller name="OFALuGre" Ts="0.5 ms">
    <estimator type="eso" omega0="700 rad/s">
      <identify leakage_min="2e-12 m3/(s*Pa)" leakage_max="3e-11 m3/(s*Pa)" flow_gain_min="0.8" flow_gain_max="1.2" time_constant="2 s"/>
    </estimator>
    <friction type="lugre" velocity="reference" r1="0" r2="0 s" z_min="-2e-5 m" z_max="2e-5 m">
      <nominal fs="300 N" fc="100 N" b1="500 s/m" b2="80 s/m" b3="900 s/m" sigma0="2.4e8 N/m"/>
    </friction>
    <adaptation type="projection">
      <theta1 min="3.5e6 1/s2" max="1.05e7 1/s2" initial="8e6 1/s2" gamma="1e15"/>
      <theta2 min="500 1/s" max="1500 1/s" initial="1200 1/s" gamma="4e8"/>
      <theta3 min="100 1/s" max="200 1/s" initial="150 1/s" gamma="2e3"/>
    </adaptation>
    <band_limit bandwidth="600 rad/s"/>
    <law type="arc" k1="120 1/s" k2s="150 1/s" k3s="0.022 V*s2/m"/>
    <valve_lead time_constant="0.3 ms"/>
  </controller>
  <sensor quantization="5 nm" noise_std="0 m" delay_samples="0"/>
  <simulation duration="50 s" integrator="rk3" accuracy="3e-3" output_interval="1 ms" seed="1"/>
  <!-- What `hydrosim test scenarios/` checks (docs/testing-scenarios.md): limits at about
       1.5 times this run's indexes, and every index within 5 % of its baseline. -->
  <expect baseline="baselines/normal_ofalugre.json" tolerance="5 %">
    <index name="Me_mm" max="0.013"/>
    <index name="saturated_fraction" max="0"/>
    <status is="ok"/>
  </expect>
</scenario>
