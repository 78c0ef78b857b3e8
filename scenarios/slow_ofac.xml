<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's slow trajectory (Sect. 4) for `hydrosim compare slow`. -->
<scenario name="slow_ofac">
  <plant file="models/bench_default.xml"/>
  <trajectory type="atan_sine" amplitude="10 mm" frequency="1.256 rad/s" ramp_time_constant="1 s"/>
  <!-- A composition of its own, not the paper's (docs/controllers.md): the tuned OFALuGre's
       blocks with the viscous friction model theta3 v instead of the LuGre one, as the paper's OFAC
       is its OFALuGre without the friction observers. The paper's composition with its gains:
       paper_gains/slow_ofac.xml.
       The same valve lead as the OFALuGre file (0.3 ms), not its <identify>: with the viscous
       model alone the friction left over flips with the velocity's sign, as leakage flow does, and
       the identifier takes it for leakage (mu 4.2 -> 9.1 um on the normal trajectory). -->
  <controller name="OFAC" Ts="0.5 ms">
    <estimator type="eso" omega0="1000 rad/s"/>
    <friction type="viscous" velocity="reference"/>
    <adaptation type="projection">
      <theta1 min="-1e7 1/s2" max="1e7 1/s2" initial="8e6 1/s2" gamma="2e7"/>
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
  <expect baseline="baselines/slow_ofac.json" tolerance="5 %">
    <index name="Me_mm" max="0.027"/>
    <index name="saturated_fraction" max="0"/>
    <status is="ok"/>
  </expect>
</scenario>
