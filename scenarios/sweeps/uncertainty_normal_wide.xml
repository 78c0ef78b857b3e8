<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's claim under a wider plant uncertainty than uncertainty_normal.xml's (docs/sweeps.md): the normal trajectory's four tuned controllers' files unchanged, the plant varied
     around bench_default.xml further than their design rules assumed. Friction parameters +-40 %,
     load mass 25-60 kg (the design's 30 kg and twice its top), bulk modulus +-40 %, total volume
     +-25 %, internal leakage x0.3-4, valve flow gain +-15 %, sensor noise 0-0.5 um std. -->
<sweep name="uncertainty_normal_wide" samples="32" seed="7" design="latin_hypercube">
  <compare trajectory="normal" scenarios=".."/>
  <parameter path="plant.friction.fs" distribution="uniform" low="180 N" high="420 N"/>
  <parameter path="plant.friction.fc" distribution="uniform" low="60 N" high="140 N"/>
  <parameter path="plant.friction.sigma0" distribution="uniform" low="1.44e8 N/m" high="3.36e8 N/m"/>
  <parameter path="plant.friction.sigma1" distribution="uniform" low="2.16e4 N*s/m" high="5.04e4 N*s/m"/>
  <parameter path="plant.friction.sigma2" distribution="uniform" low="2400 N*s/m" high="5600 N*s/m"/>
  <parameter path="plant.mechanics.mass" distribution="uniform" low="25 kg" high="60 kg"/>
  <parameter path="plant.fluid.bulk_modulus" distribution="uniform" low="1.2e8 Pa" high="2.8e8 Pa"/>
  <parameter path="plant.cylinder.total_volume" distribution="uniform" low="0.9e-4 m3" high="1.5e-4 m3"/>
  <parameter path="plant.leakage.internal" distribution="log_uniform" low="2.1e-12 m3/(s*Pa)" high="2.8e-11 m3/(s*Pa)"/>
  <parameter path="plant.valve.rated_flow" distribution="uniform" low="16.15 L/min" high="21.85 L/min"/>
  <parameter path="sensor.noise_std" distribution="uniform" low="0 um" high="0.5 um"/>
</sweep>
