<?xml version="1.0" encoding="UTF-8"?>
<!-- What the weighing is worth (docs/sweeps.md): excavator_payload.xml's OFALuGre on the same 32
     plants (the same seed, and the same parameters first, so the same samples), with the payload
     weighing frozen at its initial 0 kg: no estimate in the load, k2s as written. -->
<sweep name="excavator_payload_frozen" samples="32" seed="1" design="latin_hypercube">
  <scenario file="../mechanisms/excavator_ofalugre.xml"/>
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
  <parameter path="payload_weighing.frozen" values="true"/>
</sweep>
