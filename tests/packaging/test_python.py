#!/usr/bin/env python3
"""test_python.py BRIDGEDYN EXAMPLES - the Python package (PYTHONPATH: the build's or an
installed one) gives the same results as the program's JSON (design, codes, resonance,
frequency, simulate and its --csv history), raises with the JSON path
and the exit-code class on bad input, and runs with the GIL released."""
import json
import os
import subprocess
import sys
import tempfile
import threading
import time

import bridgedyn

exe, examples = sys.argv[1], sys.argv[2]
passed = 0


def check(ok, what):
    global passed
    print(("PASS: " if ok else "FAIL: ") + what)
    if not ok:
        sys.exit(1)
    passed += 1


def cli_json(command, path):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "r.json")
        subprocess.run([exe, command, path, "--quiet", "--json", out], check=True)
        with open(out, encoding="utf-8") as f:
            return json.load(f)


version = subprocess.run([exe, "--version"], capture_output=True, text=True).stdout.split()[1]
check(bridgedyn.version() == version, f"version {bridgedyn.version()} == the program's {version}")

simple = os.path.join(examples, "simple-20m-forces.json")
for command in ("design", "codes", "resonance"):
    got = getattr(bridgedyn, command)(simple)
    check(got == cli_json(command, simple), f"{command}(path) == bridgedyn {command} --json")

# frequency and simulate: the beam with constant forces, the beam with interaction, a deck
# with constant wheel forces and a deck with a sprung vehicle (the plate, ramp and braking)
quarter = os.path.join(examples, "quarter-car-20m.json")
deck = os.path.join(examples, "decks", "gupta1980-model-b.json")
deck_vbi = os.path.join(examples, "decks", "gupta1980-model-c-eccentric.json")
for path in (simple, quarter, deck, deck_vbi):
    for command in ("frequency", "simulate"):
        got = getattr(bridgedyn, command)(path)
        check(got == cli_json(command, path),
              f"{command}({os.path.basename(path)}) == bridgedyn {command} --json")


def cli_csv(path, *extra):
    """The columns of ``simulate --csv`` as floats."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "h.csv")
        subprocess.run([exe, "simulate", path, "--quiet", "--csv", out, *extra], check=True)
        with open(out, encoding="utf-8") as f:
            rows = [line.split(",") for line in f.read().splitlines() if not line.startswith("#")]
    return {n: [float(r[i]) for r in rows[1:]] for i, n in enumerate(rows[0])}


for path in (simple, quarter):
    got = bridgedyn.simulate(path, history=True)
    history = got.pop("history")
    check(got == cli_json("simulate", path), f"simulate({os.path.basename(path)}, history=True) "
          "== simulate --json, besides the history")
    check(history == cli_csv(path), f"its history == simulate --csv ({len(history['t_s'])} rows, "
          f"columns {', '.join(list(history)[:4])}, ...)")
at = bridgedyn.simulate(quarter, history=True, history_speed=15.0)["history"]
check(at == cli_csv(quarter, "--history-speed", "15"), "history_speed=15.0 == --history-speed 15")
# a deck's history: the deflection and moment at the governing points, the reactions
history = bridgedyn.simulate(deck, history=True)["history"]
check(history == cli_csv(deck) and "w_gov_m" in history and "R_at_0.000m_N" in history,
      f"a deck's history == simulate --csv ({len(history['t_s'])} rows, w_gov_m, R_at_0.000m_N)")
try:
    bridgedyn.simulate(simple, history_speed=15.0)
    check(False, "history_speed without history raises")
except ValueError:
    check(True, "history_speed without history=True: ValueError")
try:
    import numpy
    arr = bridgedyn.simulate(simple, history=True, arrays=True)["history"]["t_s"]
    check(isinstance(arr, numpy.ndarray), "arrays=True: numpy arrays")
except ImportError:
    # scripts/install-deps.sh installs python3-numpy: in CI the branch must run
    check(not os.environ.get("CI"), "numpy is installed in CI (arrays=True)")
    print("SKIP: numpy is not installed (arrays=True)")

with open(simple, encoding="utf-8") as f:
    as_dict = json.load(f)
from_dict, from_path = bridgedyn.design(as_dict), bridgedyn.design(simple)
check(from_dict["input"]["file"] == "<dict>", "a dict input is named <dict>")
for key in ("frequency", "method1959", "codes", "resonance", "simulation"):
    check(from_dict[key] == from_path[key], f"design(dict)[{key!r}] == design(path)[{key!r}]")
check(bridgedyn.design(simple, threads=1) == from_path, "threads=1 gives the same result")

bad = json.loads(json.dumps(as_dict))
bad["bridge"]["spans"] = ["-20 m"]
try:
    bridgedyn.design(bad)
    check(False, "a negative span raises")
except bridgedyn.InputError as e:
    check(e.where == "$.bridge.spans[0]" and e.exit_code == 3 and e.file == "<dict>"
          and e.status == "BD_ERR_INPUT" and "-20" in e.message,
          f"InputError: file {e.file}, where {e.where}, exit {e.exit_code}: {e.message}")
for command in ("frequency", "simulate"):
    try:
        getattr(bridgedyn, command)(bad)
        check(False, f"{command}: a negative span raises")
    except bridgedyn.InputError as e:
        check(e.where == "$.bridge.spans[0]" and e.exit_code == 3,
              f"{command}: InputError at {e.where}, exit {e.exit_code}")
try:
    bridgedyn.codes(os.path.join(examples, "no-such-file.json"))
    check(False, "a missing file raises")
except bridgedyn.FileError as e:
    check(e.exit_code == 4 and isinstance(e, bridgedyn.Error), f"FileError (exit 4): {e}")
try:
    bridgedyn.design(simple, rules="/nonexistent-rules")
    check(False, "a missing rules directory raises")
except bridgedyn.RulesError as e:
    check(e.exit_code == 6, f"RulesError (exit 6): {e}")
try:
    bridgedyn.design(42)
    check(False, "a number as input raises TypeError")
except TypeError:
    check(True, "TypeError for an input that is neither a dict nor a path")



def pauses_during(job):
    """(duration, longest pause of this thread) while job runs in another thread."""
    gaps, done = [], threading.Event()
    worker = threading.Thread(target=lambda: (job(), done.set()))
    t0 = last = time.monotonic()
    worker.start()
    while not done.is_set():
        now = time.monotonic()
        gaps.append(now - last)
        last = now
        time.sleep(0.001)
    worker.join()
    return time.monotonic() - t0, max(gaps)


# The GIL is released during a job: this thread keeps running while the job does.
slow = os.path.join(examples, "slab-15m.json")
duration, pause = pauses_during(lambda: bridgedyn.design(slow))
check(duration > 0.2 and pause < 0.5 * duration,
      f"other threads run during a {duration:.2f} s job (longest pause {pause:.3f} s)")
duration, pause = pauses_during(lambda: bridgedyn.simulate(slow))
check(pause < max(0.05, 0.5 * duration),
      f"other threads run during a {duration:.2f} s simulate (longest pause {pause:.3f} s)")
print(f"{passed} passed, 0 failed")
