<?xml version="1.0" encoding="UTF-8"?>
<!-- The adaptation's share (docs/sweeps.md): uncertainty_slow.xml's OFALuGre on
     the same 64 plants (the same seed, and the same parameters first, so the same samples), with
     its adaptation frozen: Gamma = 0 holds theta_hat at theta_hat(0), bit for bit as
     <adaptation type="frozen"> would (tests/test_control_blocks.cpp). -->
<sweep name="uncertainty_slow_frozen" samples="64" seed="1" design="latin_hypercube">
  <scenario file="../slow_ofalugre.xml"/>
  <parameter path="plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="plant.mechanics.mass" distribution="uniform" low="30 kg" high="45 kg"/>
  <parameter path="plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
  <parameter path="plant.cylinder.total_volume" distribution="uniform" low="0.96e-4 m3" high="1.44e-4 m3"/>
  <parameter path="plant.leakage.internal" distribution="log_uniform" low="3.5e-12 m3/(s*Pa)" high="2.1e-11 m3/(s*Pa)"/>
  <parameter path="plant.valve.rated_flow" distribution="uniform" low="17.1 L/min" high="20.9 L/min"/>
  <parameter path="sensor.noise_std" distribution="uniform" low="0 um" high="0.5 um"/>
  <parameter path="controller.adaptation.theta1.gamma" values="0"/>
  <parameter path="controller.adaptation.theta2.gamma" values="0"/>
  <parameter path="controller.adaptation.theta3.gamma" values="0"/>
</sweep>
