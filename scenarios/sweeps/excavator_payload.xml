<?xml version="1.0" encoding="UTF-8"?>
<!-- The excavator under a payload its controllers do not know (issue 17's payload sweep): the four
     shipped controllers' files (scenarios/mechanisms/excavator_{ofalugre,ofac,esoc,pi}.xml)
     unchanged; a point mass in the bucket at (0.2, -0.05, 0) m of its frame, 0 to 20 kg (the arm's
     rated load here: the largest PI still tracks, docs/mechanisms.md), and each cylinder's LuGre
     parameters and bulk modulus +-30 % as in excavator_uncertainty.xml. Ranked on the worst
     actuator. What it shows (docs/sweeps.md): the OFALuGre and OFAC files weigh the payload from
     the pressure transducers (<payload_weighing>) to 0.15 kg in every sample, schedule k2s on
     its inertia and give the bucket a design mass with part of it: none of their runs diverge,
     and OFALuGre is best in 31 of 32. -->
<sweep name="excavator_payload" samples="32" seed="1" design="latin_hypercube">
  <compare mechanism="excavator" scenarios="../mechanisms"/>
  <parameter path="mechanism.payload.link" values="bucket"/>
  <parameter path="mechanism.payload.x" values="0.2 m"/>
  <parameter path="mechanism.payload.y" values="-0.05 m"/>
  <parameter path="mechanism.payload.z" values="0 m"/>
  <parameter path="mechanism.payload.mass" distribution="uniform" low="0 kg" high="20 kg"/>
  <parameter path="actuator[boom].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[boom].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[boom].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[boom].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[boom].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[boom].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
  <parameter path="actuator[stick].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[stick].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[stick].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[stick].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[stick].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[stick].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
  <parameter path="actuator[bucket].plant.friction.fs" distribution="uniform" low="210 N" high="390 N"/>
  <parameter path="actuator[bucket].plant.friction.fc" distribution="uniform" low="70 N" high="130 N"/>
  <parameter path="actuator[bucket].plant.friction.sigma0" distribution="uniform" low="1.68e8 N/m" high="3.12e8 N/m"/>
  <parameter path="actuator[bucket].plant.friction.sigma1" distribution="uniform" low="2.52e4 N*s/m" high="4.68e4 N*s/m"/>
  <parameter path="actuator[bucket].plant.friction.sigma2" distribution="uniform" low="2800 N*s/m" high="5200 N*s/m"/>
  <parameter path="actuator[bucket].plant.fluid.bulk_modulus" distribution="uniform" low="1.4e8 Pa" high="2.6e8 Pa"/>
</sweep>
