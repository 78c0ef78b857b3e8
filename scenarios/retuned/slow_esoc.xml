<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's slow trajectory (Sect. 4) for `hydrosim compare slow`. -->
<scenario name="slow_esoc_retuned">
  <plant file="../models/bench_default.xml"/>
  <trajectory type="atan_sine" amplitude="10 mm" frequency="1.256 rad/s" ramp_time_constant="1 s"/>
  <!-- ESOC retuned by the analysis in docs/controllers.md: the observer's slowest pole moves
       from -8.5 to -202 1/s, the softer position loop keeps the sampled loop stable on the
       Stribeck branch. -->
  <controller type="ESOC" Ts="0.5 ms">
    <estimator type="eso" omega0="800 rad/s"/>
    <friction type="nominal" viscous="4000 N*s/m" coulomb="100 N" coulomb_shape="900 s/m"/>
    <law type="esoc" v1="200 1/s" v2="200 1/s" v3="100 1/s"/>
  </controller>
  <sensor quantization="5 nm" noise_std="0 m" delay_samples="0"/>
  <simulation duration="50 s" integrator="rk3" accuracy="3e-3" output_interval="1 ms" seed="1"/>
  <!-- What `hydrosim test scenarios/` checks (docs/testing-scenarios.md): limits at about
       1.5 times this run's indexes, and every index within 5 % of its baseline. -->
  <expect baseline="../baselines/retuned/slow_esoc.json" tolerance="5 %">
    <index name="Me_mm" max="0.025"/>
    <index name="saturated_fraction" max="0"/>
    <status is="ok"/>
  </expect>
</scenario>
