# SPDX-License-Identifier: Apache-2.0
# Runs from Python against the hydrosim command: the same summaries, the same timeseries, the same
# errors; a Python controller's run; results that outlive their scenario.
import _thread
import concurrent.futures
import gc
import json
import threading
from xml.etree import ElementTree

import numpy as np
import pytest

import hydrosim
from conftest import SCENARIOS, run_cli, shipped_scenarios


def without_wall_time(summary):
    s = dict(summary)
    s.pop("wall_time_s")  # the one field that differs between identical runs
    return s


def test_every_shipped_scenario_gives_the_commands_summary_bit_for_bit(hydrosim_exe, tmp_path):
    files = shipped_scenarios()
    assert len(files) >= 36, [f.name for f in files]  # 36 at this writing: bench, mechanisms, paper_gains, retuned

    def cli(k):
        out = tmp_path / f"cli{k}"
        code, _, err = run_cli(hydrosim_exe, "run", files[k], "--out", out)
        assert code == 0, err
        return json.loads((out / "summary.json").read_text())

    def python(k):
        return hydrosim.load(files[k]).run().summary

    # Two at a time each way: the Python runs release the GIL, so threads share the two cores.
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        from_cli = list(pool.map(cli, range(len(files))))
        from_python = list(pool.map(python, range(len(files))))
    for f, c, p in zip(files, from_cli, from_python):
        # json.loads reads nlohmann's shortest round-trip numbers back to the same doubles.
        assert without_wall_time(p) == without_wall_time(c), f.name
        assert p["worst"]["Me_mm"] == c["worst"]["Me_mm"], f.name


class PythonPI:
    """The C++ PI (control/PIController.cpp) written again: u = kp e + ki * sum(e Ts)."""

    signal_names = ["pi_integral_m_s"]

    def __init__(self, kp_V_per_m, ki_V_per_m_s, Ts_s):
        self.kp, self.ki, self.Ts = kp_V_per_m, ki_V_per_m_s, Ts_s
        self.integral = 0.0

    def reset(self):
        self.integral = 0.0

    def update(self, t, m):
        e = m.ref.x_m - m.y_m
        self.integral += e * self.Ts
        return self.kp * e + self.ki * self.integral

    def signal_values(self):
        return [self.integral]


def csv_text(result):
    """timeseries.csv as the command writes it: "%.10g" numbers (report/OutputFiles.cpp)."""
    lines = [",".join(result.columns)]
    columns = [result[c] for c in result.columns]
    for i in range(result.rows):
        lines.append(",".join("%.10g" % col[i] for col in columns))
    return "\n".join(lines) + "\n"


def test_a_python_pi_gives_the_cpp_pis_timeseries_bit_for_bit(hydrosim_exe, tmp_path):
    s = hydrosim.load(SCENARIOS / "normal_pi.xml")
    cpp = s.run()
    py = s.run(controller=PythonPI(1500.0, 500.0, s.sample_period_s()))
    assert py.columns == cpp.columns
    for c in cpp.columns:
        assert np.array_equal(py[c], cpp[c]), c
    assert py.summary["worst"] == cpp.summary["worst"]
    # And the arrays are timeseries.csv's columns: the command's file, to the byte.
    code, _, err = run_cli(hydrosim_exe, "run", SCENARIOS / "normal_pi.xml", "--out", tmp_path / "pi")
    assert code == 0, err
    assert csv_text(cpp) == (tmp_path / "pi" / "timeseries.csv").read_text()


def file_gains(path):
    """Each actuator's PI gains as the file writes them ("500 V/m"), read with ElementTree."""
    gains = {}
    for a in ElementTree.parse(path).getroot().iter("actuator"):
        law = a.find("controller/law")
        gains[a.get("name")] = (float(law.get("kp").split()[0]), float(law.get("ki").split()[0]))
    return gains


def test_a_python_pi_on_every_actuator_of_a_mechanism_matches_the_cpp_one():
    path = SCENARIOS / "mechanisms" / "excavator_pi.xml"
    s = hydrosim.load(path, set={"simulation.duration": "4 s"})
    gains = file_gains(path)
    assert sorted(gains) == sorted(s.actuators)
    cpp = s.run()
    py = s.run(controllers={a: PythonPI(*gains[a], s.sample_period_s(a)) for a in s.actuators})
    assert py.summary["actuators"]["boom"]["controller"] == "PythonPI"
    assert py.columns == cpp.columns
    for c in cpp.columns:
        assert np.array_equal(py[c], cpp[c]), c


def test_a_bad_file_raises_with_the_commands_message(hydrosim_exe, tmp_path):
    bad = tmp_path / "bad.xml"
    text = (SCENARIOS / "normal_pi.xml").read_text()
    text = text.replace('frequency="3.14 rad/s"', 'frequency="fast"').replace(
        'file="models/', f'file="{SCENARIOS}/models/')
    assert text.count("fast") == 1 and str(SCENARIOS) in text
    bad.write_text(text)
    code, _, err = run_cli(hydrosim_exe, "run", bad, "--out", tmp_path / "o")
    assert code == 2
    with pytest.raises(hydrosim.InputError) as e:
        hydrosim.load(bad)
    assert err.strip() == "hydrosim: error: " + str(e.value)
    assert f"{bad}:6" in str(e.value)  # file and line


def test_a_bad_set_raises_with_the_commands_message(hydrosim_exe, tmp_path):
    code, _, err = run_cli(hydrosim_exe, "run", SCENARIOS / "normal_pi.xml", "--set", "controller.law.kp=abc",
                           "--out", tmp_path / "o")
    assert code == 2
    with pytest.raises(hydrosim.InputError) as e:
        hydrosim.load(SCENARIOS / "normal_pi.xml", set={"controller.law.kp": "abc"})
    assert err.strip() == "hydrosim: error: " + str(e.value)
    with pytest.raises(hydrosim.InputError, match="no_such"):
        hydrosim.load(SCENARIOS / "normal_pi.xml", set={"controller.no_such": 1})
    # A set that holds is the command's too: kp = 2000 moves the indexes as --set does.
    code, _, err = run_cli(hydrosim_exe, "run", SCENARIOS / "normal_pi.xml", "--set", "controller.law.kp=2000",
                           "--set", "simulation.duration=4.1", "--out", tmp_path / "kp")
    assert code == 0, err
    cli = json.loads((tmp_path / "kp" / "summary.json").read_text())
    py = hydrosim.run(SCENARIOS / "normal_pi.xml", set={"controller.law.kp": 2000, "simulation.duration": 4.1})
    assert py.summary["worst"] == cli["worst"]


class Raising:
    def __init__(self, after_s):
        self.after_s = after_s

    def update(self, t, m):
        if t >= self.after_s:
            self.fail(t)
        return 0.0

    def fail(self, t):
        raise ZeroDivisionError(f"the controller's own error at {t:.4f} s")


def test_a_python_controller_that_raises_stops_the_run_with_its_traceback():
    s = hydrosim.load(SCENARIOS / "normal_pi.xml", set={"simulation.duration": "3 s"})
    with pytest.raises(hydrosim.SimulationError) as e:
        s.run(controller=Raising(0.25))
    message = str(e.value)
    assert "the Python controller 'Raising' raised in update()" in message
    assert "Traceback (most recent call last)" in message
    assert ", in fail" in message and ", in update" in message  # both frames
    assert "ZeroDivisionError: the controller's own error at 0.2500 s" in message
    assert e.value.time_s == 0.25  # the sample (Ts = 0.5 ms) at which it raised


def test_the_version_is_the_projects():
    cmake = (SCENARIOS.parent / "CMakeLists.txt").read_text()
    assert f"project(hydrosim VERSION {hydrosim.__version__} " in cmake


def test_a_controller_without_update_is_refused_before_the_run():
    s = hydrosim.load(SCENARIOS / "normal_pi.xml")
    with pytest.raises(TypeError, match="update"):
        s.run(controller=object())
    with pytest.raises(KeyError, match="no actuator 'arm'"):
        s.run(controllers={"arm": PythonPI(1, 1, 1)})


def test_results_stay_valid_after_the_scenario_and_the_result_are_gone():
    s = hydrosim.load(SCENARIOS / "normal_pi.xml", set={"simulation.duration": "4.1 s"})
    r = s.run()
    e = r["e"]
    copy = np.array(e)
    summary = dict(r.summary)
    del s
    gc.collect()
    assert np.array_equal(r["e"], copy) and r.summary == summary
    del r
    gc.collect()
    assert np.array_equal(e, copy)  # the array keeps the run's memory alive
    assert not e.flags.writeable  # a result is not changed behind its summary's back


def test_four_threads_give_the_same_results_as_one_after_the_other():
    files = ["normal_pi.xml", "normal_ofalugre.xml", "normal_esoc.xml", "mechanisms/boom_ofac.xml"]
    scenarios = [hydrosim.load(SCENARIOS / f, set={"simulation.duration": "4.1 s"}) for f in files]
    one_by_one = [s.run() for s in scenarios]
    results = [None] * 4

    def run(k):
        results[k] = scenarios[k].run(controller=PythonPI(1500.0, 500.0, 5e-4)) if k == 0 else scenarios[k].run()

    threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s, a, b in zip(files, one_by_one, results):
        assert a.columns == b.columns, s
        for c in a.columns:
            assert np.array_equal(a[c], b[c]), (s, c)


def test_ctrl_c_stops_a_run_as_it_stops_python_code():
    s = hydrosim.load(SCENARIOS / "normal_ofalugre.xml")  # 50 s simulated: about a second of wall time
    timer = threading.Timer(0.1, _thread.interrupt_main)  # what Ctrl-C does, from another thread
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        s.run()
    timer.join()
    whole = s.run()  # and the next run is whole: a row every 1 ms over the 50 s
    assert whole.rows == 50000 and whole["t"][-1] == pytest.approx(49.999, abs=1e-9)


class Interrupted:
    def update(self, t, m):
        if t >= 0.1:
            raise KeyboardInterrupt  # as Ctrl-C arrives while the controller's Python runs
        return 0.0


def test_ctrl_c_inside_a_python_controller_is_a_keyboard_interrupt_too():
    s = hydrosim.load(SCENARIOS / "normal_pi.xml", set={"simulation.duration": "2.1 s"})
    with pytest.raises(KeyboardInterrupt):
        s.run(controller=Interrupted())
    assert s.run().rows == 2100


def test_the_gil_is_released_while_cpp_integrates():
    s = hydrosim.load(SCENARIOS / "normal_ofalugre.xml", set={"simulation.duration": "4.1 s"})
    counted = 0
    t = threading.Thread(target=s.run)
    t.start()
    while t.is_alive():  # Python runs here only while the run has let go of the GIL
        counted += 1
    t.join()
    assert counted > 1000


class Returning:
    signal_names = ["a", "b"]

    def __init__(self, command, signals=(0.0, 0.0)):
        self.command, self.signals = command, signals

    def update(self, t, m):
        return self.command

    def signal_values(self):
        return list(self.signals)


@pytest.mark.parametrize("controller, message", [
    (Returning(None), "the Python controller 'Returning': update() returned no number (expected the command in V)"),
    (Returning("1 V"), "the Python controller 'Returning': update() returned no number (expected the command in V)"),
    (Returning(float("nan")), "the Returning controller's command is not finite (nan V)"),
    (Returning(0.0, [1.0]), "the Python controller 'Returning': signal_values() gave 1 values for 2 signal_names"),
])
def test_a_python_controllers_bad_answer_stops_the_run_saying_which(controller, message):
    s = hydrosim.load(SCENARIOS / "normal_pi.xml", set={"simulation.duration": "2.1 s"})
    with pytest.raises(hydrosim.SimulationError) as e:
        s.run(controller=controller)
    assert str(e.value) == "simulation failed at t = 0.000000 s: " + message
