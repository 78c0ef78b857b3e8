<?xml version="1.0" encoding="UTF-8"?>
<!-- What a payload asks of the excavator's OFALuGre (docs/mechanisms.md, "A payload the
     controllers do not know, weighed"): the shipped scenarios/mechanisms/excavator_ofalugre.xml
     with its weighing frozen (no estimate, k2s as written, the design masses without the
     payload), a point mass in the bucket at (0.2, -0.05, 0) m of its frame, 0 to 20 kg, against
     the stick's and the bucket's velocity-loop gain k2s (80 1/s shipped). A grid of 36 runs, about
     a minute on 2 cores. -->
<sweep name="excavator_payload_gains" design="grid">
  <scenario file="../mechanisms/excavator_ofalugre.xml"/>
  <parameter path="mechanism.payload.link" values="bucket"/>
  <parameter path="mechanism.payload.x" values="0.2 m"/>
  <parameter path="mechanism.payload.y" values="-0.05 m"/>
  <parameter path="mechanism.payload.z" values="0 m"/>
  <parameter path="mechanism.payload.mass" values="0 kg, 10 kg, 15 kg, 20 kg"/>
  <parameter path="payload_weighing.frozen" values="true"/>
  <parameter path="actuator[stick].controller.law.k2s" values="80, 50, 30"/>
  <parameter path="actuator[bucket].controller.law.k2s" values="80, 50, 30"/>
</sweep>
