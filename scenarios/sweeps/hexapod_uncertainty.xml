<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's claim on the hexapod under plant uncertainty: the four shipped controllers' files
     (scenarios/mechanisms/hexapod_{ofalugre,ofac,esoc,pi}.xml) unchanged, each leg's LuGre friction
     parameters and bulk modulus +-30 % on its own, which the controllers do not know (docs/sweeps.md). The ranking is taken on the worst leg, as in `compare hexapod`. -->
<sweep name="hexapod_uncertainty" samples="32" seed="1" design="latin_hypercube">
  <compare mechanism="hexapod" scenarios="../mechanisms"/>
  <parameter path="actuator[leg1].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[leg1].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[leg1].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[leg1].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[leg1].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[leg1].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
  <parameter path="actuator[leg2].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[leg2].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[leg2].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[leg2].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[leg2].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[leg2].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
  <parameter path="actuator[leg3].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[leg3].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[leg3].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[leg3].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[leg3].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[leg3].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
  <parameter path="actuator[leg4].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[leg4].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[leg4].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[leg4].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[leg4].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[leg4].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
  <parameter path="actuator[leg5].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[leg5].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[leg5].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[leg5].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[leg5].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[leg5].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
  <parameter path="actuator[leg6].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[leg6].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[leg6].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[leg6].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[leg6].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[leg6].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
</sweep>
