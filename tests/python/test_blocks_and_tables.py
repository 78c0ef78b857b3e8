# SPDX-License-Identifier: Apache-2.0
# The C++ controllers and blocks from Python, blocks of one's own in a C++ controller, and the
# tables of compare and sweep against the command's files.
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import hydrosim
from conftest import SCENARIOS, run_cli

SHORT = {"simulation.duration": "4.1 s"}  # two periods of the normal trajectory


class WrappedEstimator:
    """A Python estimator that hands every call to a C++ one (and counts them)."""

    def __init__(self, inner):
        self.inner, self.calls = inner, 0

    def reset(self):
        self.inner.reset()

    def start(self, y_m, t_s, x3_0):
        self.inner.start(y_m, t_s, x3_0)

    def advance(self, y_next_m, t_s, u_V, observer_friction, alpha2):
        self.calls += 1
        self.inner.advance(y_next_m, t_s, u_V, observer_friction, alpha2)

    def velocity(self):
        return self.inner.velocity()

    def velocity_rate(self, y_m, friction):
        return self.inner.velocity_rate(y_m, friction)

    def pressure_acceleration(self):
        return self.inner.pressure_acceleration()

    def disturbance(self):
        return self.inner.disturbance()

    def identifier(self):  # the ESO's pressure-channel identifier, whose estimates the law takes
        return self.inner.identifier()


class BiasedEstimator(WrappedEstimator):
    def velocity(self):
        return self.inner.velocity() + 1e-3  # 1 mm/s wrong


class WrappedAdaptation:
    def __init__(self, inner):
        self.inner = inner

    def reset(self):
        self.inner.reset()

    def theta(self):
        return self.inner.theta()

    def rates(self, phi, e2):
        return self.inner.rates(phi, e2)

    def advance(self, rates, dt_s):
        self.inner.advance(rates, dt_s)

    def carries_payload(self):
        return self.inner.carries_payload()


def same_columns(a, b):
    return a.columns == b.columns and all(np.array_equal(a[c], b[c]) for c in a.columns)


def test_a_python_block_wrapping_the_cpp_one_gives_the_files_controller_bit_for_bit():
    s = hydrosim.load(SCENARIOS / "normal_ofalugre.xml", set=SHORT)
    file_run = s.run()
    blocks = hydrosim.Blocks(estimator=WrappedEstimator(s.estimator()), adaptation=WrappedAdaptation(s.adaptation()))
    swapped = s.run(controller=blocks)
    assert same_columns(file_run, swapped)
    assert swapped.summary["controller"] == "OFALuGre+blocks"
    # The C++ blocks given as they are run as copies, with no Python per sample.
    assert same_columns(file_run, s.run(controller=hydrosim.Blocks(estimator=s.estimator())))
    assert same_columns(file_run, s.run(controller=s.controller()))


def test_a_swapped_block_is_the_one_that_runs():
    s = hydrosim.load(SCENARIOS / "normal_ofalugre.xml", set=SHORT)
    file_run = s.run()
    biased = s.run(controller=hydrosim.Blocks(estimator=BiasedEstimator(s.estimator())))
    assert biased.indexes["Me_mm"] != file_run.indexes["Me_mm"]
    assert not np.array_equal(biased["u"], file_run["u"])


def test_blocks_that_the_controller_does_not_have_are_refused():
    pi = hydrosim.load(SCENARIOS / "normal_pi.xml", set=SHORT)
    esoc = hydrosim.load(SCENARIOS / "normal_esoc.xml", set=SHORT)
    assert pi.estimator() is None and esoc.adaptation() is None
    with pytest.raises(ValueError, match="a PI law has no estimator or adaptation to replace"):
        pi.run(controller=hydrosim.Blocks(estimator=WrappedEstimator(esoc.estimator())))
    ofalugre = hydrosim.load(SCENARIOS / "normal_ofalugre.xml", set=SHORT)
    with pytest.raises(ValueError, match="no adaptation to replace"):
        esoc.run(controller=hydrosim.Blocks(adaptation=WrappedAdaptation(ofalugre.adaptation())))
    with pytest.raises(TypeError, match="a state estimator needs the method start"):
        esoc.run(controller=hydrosim.Blocks(estimator=object()))


def test_a_cpp_controller_from_python_is_the_files():
    s = hydrosim.load(SCENARIOS / "normal_pi.xml")
    c = s.controller()
    assert c.name == "PI" and c.signal_names == ["pi_integral_m_s"]
    m = hydrosim.Measurements()
    m.ref.x_m = 2e-3  # e = 2 mm
    # The file's PI, kp 1500 V/m and ki 500 V/(m s) at Ts = 0.5 ms: u = (kp + ki Ts) e.
    assert c.update(0.0, m) == pytest.approx((1500 + 500 * 5e-4) * 2e-3, rel=1e-15)
    assert c.signal_values() == [pytest.approx(2e-3 * 5e-4, rel=1e-15)]
    c.reset()
    assert c.signal_values() == [0.0]


def test_compare_returns_compare_json_as_a_table(hydrosim_exe, tmp_path):
    table = hydrosim.compare("normal", out=tmp_path / "py", set=SHORT, jobs=2)
    code, _, err = run_cli(hydrosim_exe, "compare", "normal", "--out", tmp_path / "cli", "--set",
                           "simulation.duration=4.1 s", "--jobs", "2")
    assert code == 0, err
    cli = json.loads((tmp_path / "cli" / "compare.json").read_text())
    py = json.loads((tmp_path / "py" / "compare.json").read_text())
    assert py["controllers"] == cli["controllers"]
    rows = table if isinstance(table, dict) else {k: table[k].to_numpy() for k in table.columns}
    assert list(rows["controller"]) == [c for c in cli["controllers"] for _ in ("cylinder", "worst")]
    for k, controller in enumerate(rows["controller"]):
        place = rows["actuator"][k]
        expected = cli["controllers"][controller]["worst" if place == "worst" else "actuators"]
        if place != "worst":
            expected = expected[place]
        assert rows["Me_mm"][k] == expected["Me_mm"] and rows["mu_mm"][k] == expected["mu_mm"]


def test_compare_of_files_writes_the_commands_compare_json(hydrosim_exe, tmp_path):
    files = [f"{SCENARIOS}/normal_esoc.xml", f"{SCENARIOS}/retuned/normal_esoc.xml"]
    table = hydrosim.compare(files, out=tmp_path / "py", set=SHORT, jobs=2)
    code, _, err = run_cli(hydrosim_exe, "compare", *files, "--out", tmp_path / "cli", "--set",
                           "simulation.duration=4.1 s", "--jobs", "2")
    assert code == 0, err
    assert (tmp_path / "py" / "compare.json").read_bytes() == (tmp_path / "cli" / "compare.json").read_bytes()
    rows = table if isinstance(table, dict) else {k: table[k].to_numpy() for k in table.columns}
    assert list(rows["controller"]) == ["normal_esoc"] * 2 + ["normal_esoc_retuned"] * 2


def test_sweep_writes_the_commands_files_and_returns_sweep_csv(hydrosim_exe, tmp_path):
    spec = tmp_path / "two.xml"
    spec.write_text(f"""<?xml version="1.0" encoding="UTF-8"?>
<sweep name="two" samples="2" seed="3" design="latin_hypercube">
  <compare trajectory="slow" scenarios="{SCENARIOS}"/>
  <parameter path="plant.mechanics.mass" distribution="uniform" low="30 kg" high="45 kg"/>
</sweep>
""")
    table = hydrosim.sweep(spec, out=tmp_path / "py", jobs=2)
    code, _, err = run_cli(hydrosim_exe, "sweep", spec, "--out", tmp_path / "cli", "--jobs", "2")
    assert code == 0, err
    text = (tmp_path / "cli" / "sweep.csv").read_text()
    assert (tmp_path / "py" / "sweep.csv").read_text() == text
    rows = list(csv.DictReader(text.splitlines()))
    assert len(rows) == 8  # 2 samples x 4 controllers
    columns = table if isinstance(table, dict) else {k: table[k].to_numpy() for k in table.columns}
    for name in rows[0]:
        for k, row in enumerate(rows):
            v = columns[name][k]
            assert (str(v) == row[name]) if isinstance(v, str) else (v == float(row[name]) or np.isnan(v) and row[name] == "nan"), (name, k)


def test_the_module_installs_into_the_interpreters_site_packages(tmp_path):
    build, install_dir = os.environ["HYDROSIM_BUILD_DIR"], os.environ["HYDROSIM_PYTHON_INSTALL_DIR"]
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", prefix], check=True, capture_output=True)
    site = prefix / install_dir
    assert (site / "hydrosim" / "__init__.py").is_file()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    p = subprocess.run([os.environ["HYDROSIM_PYTHON"], "-c", "import hydrosim, sys; "
                        "r = hydrosim.run(sys.argv[1], set={'simulation.duration': 4.1}); "
                        "print(hydrosim.__file__); print(repr(r.indexes['Me_mm']))",
                        str(SCENARIOS / "normal_pi.xml")], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    where, me = p.stdout.split()
    assert pathlib.Path(where).is_relative_to(site)
    assert float(me) == hydrosim.run(SCENARIOS / "normal_pi.xml", set=SHORT).indexes["Me_mm"]


def test_compare_refuses_what_the_command_refuses(hydrosim_exe, tmp_path):
    code, _, err = run_cli(hydrosim_exe, "compare", "crane", "--out", tmp_path / "cli")
    assert code == 2
    with pytest.raises(hydrosim.InputError) as e:
        hydrosim.compare("crane", out=tmp_path / "py")
    assert err.strip() == "hydrosim: error: " + str(e.value)
    assert not (tmp_path / "py").exists()  # nothing written
