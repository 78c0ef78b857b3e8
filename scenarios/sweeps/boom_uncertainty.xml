<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's claim on the boom under plant uncertainty: the four shipped controllers' files
     (scenarios/mechanisms/boom_{ofalugre,ofac,esoc,pi}.xml) unchanged, the cylinder's LuGre friction
     parameters +-30 % and its bulk modulus +-30 %, which the controllers do not know (docs/sweeps.md). -->
<sweep name="boom_uncertainty" samples="32" seed="1" design="latin_hypercube">
  <compare mechanism="boom" scenarios="../mechanisms"/>
  <parameter path="actuator[boom].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[boom].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[boom].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[boom].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[boom].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[boom].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
</sweep>
