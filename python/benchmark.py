# SPDX-License-Identifier: Apache-2.0
"""A benchmark, not a test (docs/python.md): the simulation time of one scenario run
  - by the command:                   hydrosim run SCENARIO (its summary.json's wall_time_s)
  - from Python with the file's C++ controller
  - from Python with a Python PI (the C++ PI written again, one Python call per sample)
each the median of --runs runs, in alternation, with the ratios to the command's. The runs' own
wall_time_s is the integration alone (no process start, no import, no file writing).

  PYTHONPATH=build/python /usr/bin/python3 python/benchmark.py --hydrosim build/hydrosim [--runs 7]
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import tempfile

import hydrosim


class PythonPI:
    def __init__(self, kp_V_per_m, ki_V_per_m_s, Ts_s):
        self.kp, self.ki, self.Ts = kp_V_per_m, ki_V_per_m_s, Ts_s
        self.integral = 0.0

    def reset(self):
        self.integral = 0.0

    def update(self, t, m):
        e = m.ref.x_m - m.y_m
        self.integral += e * self.Ts
        return self.kp * e + self.ki * self.integral


def main():
    here = pathlib.Path(__file__).resolve().parent.parent
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--hydrosim", default=str(here / "build" / "hydrosim"), help="the hydrosim command")
    p.add_argument("--scenario", default=str(here / "scenarios" / "normal_pi.xml"))
    p.add_argument("--runs", type=int, default=7)
    a = p.parse_args()

    scenario = hydrosim.load(a.scenario)
    if scenario.controller_name() != "PI":
        p.error("the scenario's controller must be a PI (kp 1500 V/m, ki 500 V/(m s)) to compare with the Python PI")
    Ts = scenario.sample_period_s()
    times = {"command": [], "python, C++ PI": [], "python, Python PI": []}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(a.runs):
            out = os.path.join(tmp, "run")
            subprocess.run([a.hydrosim, "run", a.scenario, "--out", out], check=True, capture_output=True)
            times["command"].append(json.loads(pathlib.Path(out, "summary.json").read_text())["wall_time_s"])
            times["python, C++ PI"].append(scenario.run().summary["wall_time_s"])
            times["python, Python PI"].append(
                scenario.run(controller=PythonPI(1500.0, 500.0, Ts)).summary["wall_time_s"])
    base = statistics.median(times["command"])
    print(f"{scenario.name}: {scenario.duration_s:g} s simulated at {1 / Ts:g} Hz, {a.runs} runs each, in alternation")
    print(f"{'run':<20} {'min [s]':>8} {'median [s]':>10} {'max [s]':>8} {'/ command':>10}")
    for name, t in times.items():
        print(f"{name:<20} {min(t):8.3f} {statistics.median(t):10.3f} {max(t):8.3f} "
              f"{statistics.median(t) / base:10.3f}")


if __name__ == "__main__":
    main()
