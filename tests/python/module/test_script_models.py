"""A PythonModel inside a Python process (the interpreter is the host's): fields, reload, errors."""
import hashlib
import textwrap

import pytest

import leme

SCRIPT = textwrap.dedent('''
    FIELDS = {
        "Acc_U_Rate": {"type": "double", "unit": "1/s", "default": 2.0},
        "Acc_Y_Total": {"type": "double", "state": True},
    }
    DEPENDS = {"Acc_Y_Total": ["Acc_U_Rate"]}

    def step(f):
        f.Acc_Y_Total += f.Acc_U_Rate * 0.1

    ENTRY_POINTS = {"Step": step}
''')

SCENARIO = textwrap.dedent('''
    model Acc : PythonModel
      Python_P_Script = "acc.py"
    task T
      Acc.Step
    schedule T period 0.1
''')


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "acc.py").write_text(SCRIPT)
    (tmp_path / "scenario.leme").write_text(SCENARIO)
    return tmp_path


def test_script_fields_and_a_journaled_reload(folder):
    sim = leme.Simulator(str(folder))
    sim.run(until=0.9)                                   # ten steps of 0.2
    assert sim["Acc.Acc_Y_Total"] == pytest.approx(2.0, abs=1e-12)
    edited = SCRIPT.replace("f.Acc_U_Rate * 0.1", "f.Acc_U_Rate * 1.0")
    (folder / "acc.py").write_text(edited)
    sim.reload("Acc")
    sim.run(until=1.0)                                   # one step of 2: the total went on
    assert sim["Acc.Acc_Y_Total"] == pytest.approx(4.0, abs=1e-12)
    code = hashlib.sha256(edited.encode()).hexdigest()[:16]
    assert sim["Acc.Python_Y_CodeHash"] == code
    reloads = [line for line in sim.journal.splitlines() if " reload " in line]
    assert reloads == [f"1         reload   Acc                               {code}"]


def test_a_script_that_raises_names_its_line(folder):
    (folder / "acc.py").write_text(SCRIPT.replace("f.Acc_U_Rate * 0.1", "f.Acc_U_Rate / 0"))
    sim = leme.Simulator(str(folder))
    with pytest.raises(RuntimeError, match=r"acc.py:9: ZeroDivisionError"):
        sim.run(until=1.0)


def test_a_missing_script_is_a_scenario_error(folder):
    (folder / "acc.py").unlink()
    with pytest.raises(ValueError, match=r"scenario.leme:3:\d+: error: .*acc.py: cannot read"):
        leme.Simulator(str(folder))
