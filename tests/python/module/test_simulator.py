"""The leme module drives the kernel: load, run, step, read, steer, record, journal, snapshot."""
import math
import subprocess

import numpy as np
import pytest

import leme


def test_runs_to_a_time_and_reads_fields_as_python_values(scenario):
    sim = leme.Simulator(scenario("testing"))
    assert sim.time == 0.0
    sim.run(until=10.0)
    assert sim.time == 10.0
    # x'' = -(k/m) x with k = 4, m = 1, x(0) = 1: x = cos 2t (docs/writing-a-model.md).
    assert sim["Spring.Osc_Y_Position"] == pytest.approx(math.cos(20.0), abs=1e-9)
    assert sim["Sensor.Gain_Y_Output"] == pytest.approx(2 * math.cos(20.0) + 0.5, abs=1e-9)
    # Ticks counts once a second from 0.5 s: ten steps by 10 s.
    assert sim["Ticks.Cnt_Y_Count"] == 10 and isinstance(sim["Ticks.Cnt_Y_Count"], int)
    assert sim["Ticks.Cnt_Y_Even"] is True
    assert sim["Ticks.Cnt_P_Mode"] == "Up"
    attitude = sim["Body.Spin_Y_Attitude"]
    assert isinstance(attitude, np.ndarray) and attitude.shape == (4,)
    # A turn of 0.1 rad/s about Z for 10 s: q = (0, 0, sin 0.5, cos 0.5).
    assert attitude == pytest.approx([0, 0, math.sin(0.5), math.cos(0.5)], abs=1e-9)
    assert sim["Body.Spin_Y_Attitude[3]"] == pytest.approx(math.cos(0.5), abs=1e-9)


def test_step_runs_the_next_instant(scenario):
    sim = leme.Simulator(scenario("testing"))
    sim.step()
    assert sim.time == 0.0
    sim.step()
    assert sim.time == pytest.approx(0.1)


def test_set_force_unforce_and_trigger(scenario):
    sim = leme.Simulator(scenario("testing"))
    sim.set("Ticks.Cnt_P_Increment", 5)
    sim.run(until=2.0)                                   # steps at 0.5 and 1.5
    assert sim["Ticks.Cnt_Y_Count"] == 10
    sim.trigger("Ticks.Step")
    assert sim["Ticks.Cnt_Y_Count"] == 15
    sim.force("Sensor.Gain_U_Input", 1.25)
    sim.run(until=3.0)
    assert sim["Sensor.Gain_Y_Output"] == 2 * 1.25 + 0.5
    sim.unforce("Sensor.Gain_U_Input")
    sim.run(until=4.0)
    assert sim["Sensor.Gain_Y_Output"] == pytest.approx(2 * math.cos(8.0) + 0.5, abs=1e-9)
    sim.set("Ticks.Cnt_P_Mode", "Down")
    assert sim["Ticks.Cnt_P_Mode"] == "Down"
    with pytest.raises(ValueError, match=r"Ticks.Cnt_P_Increment.*range"):
        sim.set("Ticks.Cnt_P_Increment", -5)
    with pytest.raises(KeyError, match="did you mean"):
        sim["Ticks.Cnt_Y_Cuont"]


def test_record_gives_numpy_arrays(scenario):
    sim = leme.Simulator(scenario("testing"))
    rec = sim.record(["Spring.Osc_Y_Position", "Body.Spin_Y_Attitude"], every=1.0)
    sim.run(until=10.0)
    assert np.array_equal(rec.time, np.arange(11.0))
    assert rec["Spring.Osc_Y_Position"] == pytest.approx(np.cos(2 * rec.time), abs=1e-9)
    assert rec["Body.Spin_Y_Attitude"].shape == (11, 4)


def test_snapshot_and_restore_give_the_same_bits(scenario):
    sim = leme.Simulator(scenario("testing"))
    sim.run(until=5.0)
    saved = sim.snapshot()
    sim.run(until=10.0)
    after = sim.text("Spring.Osc_Y_Position")
    sim.restore(saved)
    assert sim.time == 5.0
    sim.run(until=10.0)
    assert sim.text("Spring.Osc_Y_Position") == after


# Same kernel, same bits: the journal of a run steered from Python, replayed by leme-cli, prints
# the same final values, to the last digit.
def test_a_journal_from_python_gives_the_same_final_values_in_leme_cli(scenario, leme_cli,
                                                                         tmp_path):
    paths = ["Controller.Ctrl_Y_PointingError", "AttDet.AttDet_Y_Mode",
             "SCDynamics.SCDyn_Y_Attitude_J", "FDIR.FDIR_Y_STRFault"]
    sim = leme.Simulator(scenario("baseline"))
    sim.run(until=20.0)
    sim.force("STR.STR_Y_Valid", False)
    sim.run(until=40.0)
    assert sim["AttDet.AttDet_Y_Mode"] == "TRIAD"  # the fault is confirmed after ten checks
    sim.unforce("STR.STR_Y_Valid")
    sim.set("SCDynamics.SCDyn_Y_Rate_B[2]", 0.01)
    sim.run(until=60.0)
    journal = tmp_path / "steered.journal"
    sim.write_journal(str(journal))
    out = subprocess.run([leme_cli, "run", scenario("baseline"), "--journal", str(journal),
                          "--until", "60", "--print-final", ",".join(paths)],
                         check=True, capture_output=True, text=True).stdout
    printed = dict(line.split(" = ") for line in out.splitlines())
    assert printed == {p: sim.text(p) for p in paths}


def test_replay_applies_a_journal_as_the_clock_reaches_it(scenario, tmp_path):
    journal = tmp_path / "j.journal"
    journal.write_text("2.0 set Ticks.Cnt_P_Increment 100\n")
    sim = leme.Simulator(scenario("testing"))
    sim.replay(str(journal))
    sim.run(until=3.0)                                   # steps at 0.5, 1.5 (+1), 2.5 (+100)
    assert sim["Ticks.Cnt_Y_Count"] == 102
    assert "set      Ticks.Cnt_P_Increment" in sim.journal
    bad = tmp_path / "bad.journal"
    bad.write_text("1 frce Ticks.Cnt_P_Increment 1\n")
    with pytest.raises(ValueError, match=r"bad.journal:1:3: error: unknown command"):
        sim.replay(str(bad))
