#!/usr/bin/env python3
"""Tests of leme-batch and of the HDF5 output of leme-cli (docs/batch.md).

usage: test_batch.py CASE LEME_BATCH LEME_CLI MPIRUN SOURCE_DIR

CASE is one of
  serial     a 20-run sweep under `mpirun -np 2 --oversubscribe` gives bit for bit the final
             values of 20 serial `leme-cli run --set ...` invocations (the reference: the same
             runs made one by one by the other front end), in results.h5 and summary.csv, and
             `leme-batch SWEEP --run K` prints the same values; the kept series are there.
  resume     a batch killed half-way (SIGKILL to mpirun and its ranks) resumes: the second start
             runs only the missing runs (the stored records are untouched), and the results are
             those of an uninterrupted one-process batch of the same sweep.
  failing    a run whose parameter the kernel refuses is recorded with the kernel's reason, the
             others finish (exit 0: the results are written); a stored record of another width
             is refused by its file name; a sweep without parameters is one run, also on two
             ranks (fewer runs than ranks); a sweep with errors is refused at file:line:column,
             nothing run.
  start      a sweep that starts every run from a recorded session's node at t (`start session`)
             or from a snapshot (`start snapshot`) gives the values of `leme-cli run --restore
             SNAPSHOT --set ...` from the snapshot the same session's run took at t; an `until`
             before the start is refused at its line.
  journals   `vary journal list A, B` replays one journal in each run: the values of
             `leme-cli run --journal A` and `--journal B`; a journal the scenario refuses is
             reported at its file:line before anything runs.
  record_h5  `leme-cli run --record FILE.h5` and `leme-cli export --h5` have the columns, the
             values (exactly) of the CSV of the same run, and the units and descriptions that
             `leme-cli fields` lists.
Needs python3-h5py (Debian). Runs as root too (the Open MPI variables below).
"""

import csv
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

CASE, BATCH, CLI, MPIRUN, SOURCE = sys.argv[1:6]
SWEEPS = os.path.join(SOURCE, "tests", "batch", "sweeps")
BASELINE = os.path.join(SOURCE, "scenarios", "baseline")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
failures = []
# The timeouts below are the ordinary build's; CTest passes LEME_TEST_TIMEOUT_FACTOR (5 in a
# sanitizer build, tests/CMakeLists.txt), by which they are multiplied.
SLOWER = float(os.environ.get("LEME_TEST_TIMEOUT_FACTOR", "1"))


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def run(args, expect=0, **kw):
    p = subprocess.run(args, capture_output=True, text=True, env=ENV, timeout=600 * SLOWER, **kw)
    if p.returncode != expect:
        print("command:", " ".join(args), "\nexit", p.returncode, "\nstdout:", p.stdout,
              "\nstderr:", p.stderr)
        sys.exit(f"{args[0]} exited {p.returncode}, expected {expect}")
    return p


def mpirun(n, sweep, out, expect=0):
    return run([MPIRUN, "-np", str(n), "--oversubscribe", BATCH, sweep, "--out", out], expect)


def read_summary(out):
    with open(os.path.join(out, "summary.csv")) as f:
        return list(csv.DictReader(f))


def print_final_values(stdout):
    """`PATH = VALUE` lines (leme-cli --print-final, leme-batch --run) as column -> float."""
    values = {}
    for line in stdout.splitlines():
        if " = " not in line:
            continue
        path, text = line.split(" = ", 1)
        if text.startswith("["):
            for i, item in enumerate(text[1:-1].split(",")):
                values[f"{path}[{i}]"] = float(item)
        else:
            try:
                values[path] = float(text)
            except ValueError:
                values[path] = text
    return values


def case_serial():
    sweep = os.path.join(SWEEPS, "mc20.sweep")
    with tempfile.TemporaryDirectory() as out:
        p = mpirun(2, sweep, out)
        check(re.search(r"leme-batch: 20/20 done, 0 failed, [0-9.]+ runs/s, 0:00:00 left",
                        p.stderr) is not None, f"the progress line: {p.stderr}")
        rows = read_summary(out)
        check(len(rows) == 20, f"20 rows in summary.csv, got {len(rows)}")
        h5 = h5py.File(os.path.join(out, "results.h5"), "r")
        table = h5["runs"][:]
        params = [c.decode() if isinstance(c, bytes) else c
                  for c in h5["runs"].attrs["parameter_columns"]]
        finals = [c.decode() if isinstance(c, bytes) else c
                  for c in h5["runs"].attrs["final_columns"]]
        check(params == ["Controller.Ctrl_P_Kp", "SCDynamics.SCDyn_Y_Rate_B[0]",
                         "STR.STR_P_NoiseStdDev", "STR.STR_P_Seed"], f"parameter columns {params}")
        check(len(finals) == 1 + 3 + 4, f"final columns {finals}")
        with open(sweep) as f:
            check(h5.attrs["sweep"] == f.read(), "the sweep's text is an attribute")
        with open(os.path.join(BASELINE, "scenario.leme")) as f:
            check(f.read() in list(h5.attrs["scenario_texts"]), "the scenario's text too")
        units = dict(zip([c.decode() if isinstance(c, bytes) else c
                          for c in h5["runs"].attrs["columns"]],
                         [u.decode() if isinstance(u, bytes) else u
                          for u in h5["runs"].attrs["units"]]))
        check(units["Controller.Ctrl_Y_PointingError"] == "rad", f"units {units}")
        for k, row in enumerate(rows):
            check(row["status"] == "ok", f"run {k}: {row['status']} {row['error']}")
            # The same run by leme-cli, from the parameter values the batch reports.
            args = [CLI, "run", BASELINE, "--until", "4"]
            for p in params:
                args += ["--set", f"{p}={row[p]}"]
            args += ["--print-final", "Controller.Ctrl_Y_PointingError,SCDynamics.SCDyn_Y_Rate_B,"
                                      "SCDynamics.SCDyn_Y_Attitude_J"]
            reference = print_final_values(run(args).stdout)
            for column in finals:
                # A kept final value of a varied field is named final:PATH.
                ref = reference[column.removeprefix("final:")]
                check(float(row[column]) == ref,
                      f"run {k} {column}: batch {row[column]} != leme-cli {ref!r}")
                check(table[k][column] == ref,
                      f"run {k} {column}: results.h5 {table[k][column]!r} != leme-cli")
            series = h5[f"series/run_{k:06d}"][:]
            # Every 0.5 s from the first instant (t = 0) to 4 s: 0, 0.5, ..., 4.
            check(len(series) == 9, f"run {k}: {len(series)} series rows")
            check(series["Controller.Ctrl_Y_PointingError"][-1] ==
                  reference["Controller.Ctrl_Y_PointingError"], f"run {k}: last series value")
        # Run K alone prints the same bits, under the table's column names (final:PATH apart
        # from the parameter PATH).
        alone = print_final_values(run([BATCH, sweep, "--run", "13"]).stdout)
        for column in params + finals:
            check(column in alone and alone[column] == float(rows[13][column]),
                  f"--run 13 {column}: {alone.get(column)!r} != {rows[13][column]}")
        # The draws differ from run to run (a seeded Monte Carlo, not one value twenty times).
        draws = {row["SCDynamics.SCDyn_Y_Rate_B[0]"] for row in rows}
        check(len(draws) == 20, f"20 different draws, got {len(draws)}")


def ranks_writing_to(out):
    """The live processes (not zombies) whose command line names `out`: this test's ranks."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                args = f.read().split(b"\0")
            with open(f"/proc/{entry}/stat") as f:
                state = f.read().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if out.encode() in args and state != "Z":
            pids.append(int(entry))
    return pids


def case_resume():
    sweep = os.path.join(SWEEPS, "slow.sweep")
    with tempfile.TemporaryDirectory() as out, tempfile.TemporaryDirectory() as whole:
        runs = os.path.join(out, "runs")
        p = subprocess.Popen([MPIRUN, "-np", "2", "--oversubscribe", BATCH, sweep, "--out", out],
                             env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             start_new_session=True)
        deadline = time.time() + 300 * SLOWER
        while time.time() < deadline and p.poll() is None:
            if os.path.isdir(runs) and len([f for f in os.listdir(runs)
                                            if f.endswith(".run")]) >= 2:
                break
            time.sleep(0.05)
        os.killpg(p.pid, signal.SIGKILL)  # mpirun, no chance to clean up
        p.wait()
        # Its ranks may be in a process group of their own: kill them by id too, and wait until
        # they are gone (one may be in the middle of storing a record).
        for pid in ranks_writing_to(out):
            os.kill(pid, signal.SIGKILL)
        deadline = time.time() + 10 * SLOWER
        while ranks_writing_to(out) and time.time() < deadline:
            time.sleep(0.05)
        before = {f: os.stat(os.path.join(runs, f)).st_mtime_ns
                  for f in os.listdir(runs) if f.endswith(".run")}
        check(2 <= len(before) < 8, f"killed with {len(before)} of 8 runs stored")
        check(not os.path.exists(os.path.join(out, "results.h5")), "no results.h5 after a kill")
        second = mpirun(2, sweep, out)
        expected = f"8 runs, {len(before)} already in {out}, {8 - len(before)} to run"
        check(expected in second.stderr, f"resume says '{expected}': {second.stderr}")
        after = {f: os.stat(os.path.join(runs, f)).st_mtime_ns for f in os.listdir(runs)
                 if f.endswith(".run")}
        check(len(after) == 8, f"8 runs stored, got {len(after)}")
        check(all(after[f] == t for f, t in before.items()), "stored runs were not run again")
        # The reference: the same sweep uninterrupted, in one process, without mpirun.
        run([BATCH, sweep, "--out", whole])
        resumed, reference = read_summary(out), read_summary(whole)
        for a, b in zip(resumed, reference):
            for column in a:
                if column != "wall_s":
                    check(a[column] == b[column], f"run {a['run']} {column}: {a[column]} "
                                                  f"resumed != {b[column]} uninterrupted")
        h5 = h5py.File(os.path.join(out, "results.h5"), "r")
        check(len(h5["runs"]) == 8, "8 rows in results.h5")
        third = mpirun(2, sweep, out)
        check("8 already in" in third.stderr and "0 to run" in third.stderr,
              "a complete batch runs nothing again")


def case_failing():
    with tempfile.TemporaryDirectory() as out:
        p = mpirun(2, os.path.join(SWEEPS, "failing.sweep"), out)
        rows = read_summary(out)
        check([r["status"] for r in rows] == ["ok", "failed", "ok"], f"statuses {rows}")
        check("Bogus" in rows[1]["error"] and "Ctrl_P_Mode" in rows[1]["error"],
              f"the error names the field and the value: {rows[1]['error']}")
        check("run 1 failed" in p.stderr, "the failure is reported on the terminal")
        check(rows[0]["Controller.Ctrl_Y_PointingError"] ==
              rows[2]["Controller.Ctrl_Y_PointingError"] != "",
              "the two good runs (same parameters) finish with the same value")
        table = h5py.File(os.path.join(out, "results.h5"), "r")["runs"][:]
        check(np.isnan(table[1]["Controller.Ctrl_Y_PointingError"]), "a failed run's final is NaN")
        # A stored record of the same sweep but another width (as a leme-batch built from other
        # model code would leave) is refused by name, not read out of bounds.
        record = os.path.join(out, "runs", "000002.run")
        with open(record) as f:
            text = f.read()
        with open(record, "w") as f:
            f.write(re.sub(r"^final (.*)$", r"final \1 1.5", text, flags=re.M))
        p = mpirun(2, os.path.join(SWEEPS, "failing.sweep"), out, expect=2)
        check(f"{record}: 1 parameters and 2 final values, the sweep has 1 and 1" in p.stderr,
              f"the record of another width is named: {p.stderr}")
    with tempfile.TemporaryDirectory() as d:
        # No parameters: one run, an empty list of parameter columns (a case once refused),
        # on two ranks: fewer runs than ranks, the idle worker is stopped and the batch ends.
        with open(f"{d}/plain.sweep", "w") as f:
            f.write(f"scenario {BASELINE}\nuntil 1\nkeep final Controller.Ctrl_Y_PointingError\n")
        mpirun(2, f"{d}/plain.sweep", f"{d}/out")
        h5 = h5py.File(f"{d}/out/results.h5", "r")
        check(len(h5["runs"]) == 1 and len(h5["runs"].attrs["parameter_columns"]) == 0,
              "a sweep without parameters")
    with tempfile.TemporaryDirectory() as parent:
        out = os.path.join(parent, "out")
        bad = os.path.join(SWEEPS, "bad.sweep")
        p = run([BATCH, bad, "--out", out], expect=2)
        check(f"{bad}:3:38: error: vary Controller.Ctrl_P_Kp range: expected step or count, "
              f"got \"stride\"" in p.stderr, f"the range error at its word: {p.stderr}")
        check(not os.path.exists(out), "nothing is written for a sweep with errors")
        p = run([BATCH, bad, "--list"], expect=2)
        check(f"{bad}:3:" in p.stderr, "--list refuses it too")


def case_start():
    with tempfile.TemporaryDirectory() as d:
        run([CLI, "run", BASELINE, "--until", "6", "--session", f"{d}/session", "--snapshot-at",
             f"3={d}/at3.snap"])
        body = ("until 6\nvary Controller.Ctrl_P_Kp list 50, 400\n"
                "keep final Controller.Ctrl_Y_PointingError\n")
        with open(f"{d}/session.sweep", "w") as f:
            f.write("start session session 0 3\n" + body)  # paths relative to the sweep file
        with open(f"{d}/snapshot.sweep", "w") as f:
            f.write(f"scenario {BASELINE}\nstart snapshot at3.snap\n" + body)
        for name in ["session", "snapshot"]:
            run([BATCH, f"{d}/{name}.sweep", "--out", f"{d}/{name}"])
            rows = read_summary(f"{d}/{name}")
            for row in rows:
                reference = print_final_values(run(
                    [CLI, "run", BASELINE, "--restore", f"{d}/at3.snap", "--until", "6", "--set",
                     f"Controller.Ctrl_P_Kp={row['Controller.Ctrl_P_Kp']}", "--print-final",
                     "Controller.Ctrl_Y_PointingError"]).stdout)
                check(float(row["Controller.Ctrl_Y_PointingError"]) ==
                      reference["Controller.Ctrl_Y_PointingError"],
                      f"start {name}, Kp {row['Controller.Ctrl_P_Kp']}: {row} != {reference}")
        h5 = h5py.File(f"{d}/session/results.h5", "r")
        check(h5.attrs["start_s"] == 3.0, "the start time is an attribute")
        # An end before the start is refused at the until line, nothing run.
        with open(f"{d}/early.sweep", "w") as f:
            f.write("start session session 0 3\nuntil 2\n"
                    "keep final Controller.Ctrl_Y_PointingError\n")
        p = run([BATCH, f"{d}/early.sweep", "--out", f"{d}/early"], expect=2)
        check(f"{d}/early.sweep:2:7: error: until 2 s is before the start at 3 s" in p.stderr,
              f"until before the start, at its line: {p.stderr}")
        check(not os.path.exists(f"{d}/early"), "nothing run before the start")


def case_journals():
    with tempfile.TemporaryDirectory() as d:
        with open(f"{d}/str-fails.journal", "w") as f:
            f.write("1 force STR.STR_Y_Valid false\n")
        with open(f"{d}/gain.journal", "w") as f:
            f.write("0.5 set Controller.Ctrl_P_Kp 300\n")
        with open(f"{d}/bad.journal", "w") as f:
            f.write("0.5 set Controller.Ctrl_P_Kp 300\n1 set Controller.Ctrl_P_Nope 1\n")
        finals = "Controller.Ctrl_Y_PointingError,FDIR.FDIR_Y_STRFault"
        with open(f"{d}/j.sweep", "w") as f:
            f.write(f"scenario {BASELINE}\nuntil 15\nvary journal list str-fails.journal, "
                    f"gain.journal\nvary Controller.Ctrl_P_Kd list 300, 500\n"
                    f"keep final {finals}\n")
        run([BATCH, f"{d}/j.sweep", "--out", f"{d}/out"])
        rows = read_summary(f"{d}/out")
        check([os.path.basename(r["journal"]) for r in rows] ==
              ["str-fails.journal"] * 2 + ["gain.journal"] * 2, f"journal column {rows}")
        for row in rows:
            reference = print_final_values(run(
                [CLI, "run", BASELINE, "--until", "15", "--journal", row["journal"], "--set",
                 f"Controller.Ctrl_P_Kd={row['Controller.Ctrl_P_Kd']}", "--print-final",
                 finals]).stdout)
            check(float(row["Controller.Ctrl_Y_PointingError"]) ==
                  reference["Controller.Ctrl_Y_PointingError"], f"{row} != {reference}")
            fault = reference["FDIR.FDIR_Y_STRFault"] == "true"
            check(float(row["FDIR.FDIR_Y_STRFault"]) == fault, f"{row}: the fault flag")
        check(rows[0]["FDIR.FDIR_Y_STRFault"] == "1" and rows[2]["FDIR.FDIR_Y_STRFault"] == "0",
              "the star tracker fails in the first journal's runs only")
        with open(f"{d}/bad.sweep", "w") as f:
            f.write(f"scenario {BASELINE}\nuntil 15\nvary journal list gain.journal, bad.journal"
                    f"\nkeep final {finals}\n")
        p = run([BATCH, f"{d}/bad.sweep", "--out", f"{d}/bad"], expect=2)
        check(f"{d}/bad.journal:2:" in p.stderr and "Ctrl_P_Nope" in p.stderr,
              f"the journal's error at its line: {p.stderr}")
        check(not os.path.exists(f"{d}/bad"), "nothing run")


def case_record_h5():
    fields = "SCDynamics.SCDyn_Y_Rate_B,Controller.Ctrl_Y_PointingError,AttDet.AttDet_Y_Mode," \
             "FDIR.FDIR_Y_STRFault"
    with tempfile.TemporaryDirectory() as d:
        common = [CLI, "run", BASELINE, "--until", "3", "--every", "0.5", "--fields", fields,
                  "--force", "STR.STR_Y_Valid=false"]
        run(common + ["--record", f"{d}/run.csv"])
        run(common + ["--record", f"{d}/run.h5", "--session", f"{d}/session",
                      "--session-fields", fields])
        with open(f"{d}/run.csv") as f:
            header, *rows = list(csv.reader(f))
        h5 = h5py.File(f"{d}/run.h5", "r")
        records = h5["records"]
        names = [c.decode() if isinstance(c, bytes) else c for c in records.attrs["columns"]]
        check(names == header, f"HDF5 columns {names} != CSV header {header}")
        check(list(records.dtype.names) == header, "the compound members are the columns")
        check(len(records) == len(rows), f"{len(records)} HDF5 rows, {len(rows)} CSV rows")
        for i, row in enumerate(rows):
            for j, name in enumerate(header):
                check(records[i][name] == float(row[j]), f"row {i} {name}: "
                                                         f"{records[i][name]!r} != {row[j]}")
        # Units and descriptions: what `leme-cli fields` lists for each field.
        listed = {}
        for line in run([CLI, "fields", BASELINE]).stdout.splitlines():
            path, _, unit, _, description = line.split("\t")
            listed[path] = ("" if unit == "-" else unit, description)
        units = [u.decode() if isinstance(u, bytes) else u for u in records.attrs["units"]]
        descriptions = [u.decode() if isinstance(u, bytes) else u
                        for u in records.attrs["descriptions"]]
        check(units[0] == "s", "time in s")
        for name, unit, description in zip(header[1:], units[1:], descriptions[1:]):
            path = name.split("[")[0]
            check((unit, description) == listed[path], f"{name}: {unit!r}, {description!r} "
                                                       f"!= {listed[path]}")
        # export of the session the same run recorded: the same table as its CSV export.
        run([CLI, "export", f"{d}/session", "--node", "0", "--fields", fields, "--csv",
             f"{d}/export.csv", "--h5", f"{d}/export.h5"])
        with open(f"{d}/export.csv") as f:
            header, *rows = list(csv.reader(f))
        exported = h5py.File(f"{d}/export.h5", "r")["records"]
        check(list(exported.dtype.names) == header, "export: the columns")
        check(len(exported) == len(rows) > 0, "export: the rows")
        for i, row in enumerate(rows):
            check(all(exported[i][n] == float(row[j]) for j, n in enumerate(header)),
                  f"export row {i}")


{"serial": case_serial, "resume": case_resume, "failing": case_failing, "start": case_start,
 "journals": case_journals,
 "record_h5": case_record_h5}[CASE]()
if failures:
    sys.exit(f"{len(failures)} failed checks")
print(f"{CASE}: all checks passed")
