#!/usr/bin/env python3
"""Validate every command's JSON output of every example against
schema/bridgedyn-output.schema.json, and check that the facts several
commands write agree (one source of truth):
  - frequency --json and design --json write the same cross_checks (keys and values);
  - codes --json writes the design's code comparison, resonance --json its
    bands, v/s and alpha rows (resonance runs no sweep: no critical-speed row);
  - with interaction, design's simulation.per_speed[] statistics are those of
    simulate --json's results[].statistics;
  - the deck examples (examples/decks): design lists frequency's modes with
    their kinds, f1 is the first bending mode, the design's deck sweep and
    governing point are simulate's.
Usage: check_outputs.py OUTDIR (the examples tests write OUTDIR/NAME.COMMAND.json).
Prints one PASS/FAIL line per check and "N passed, N failed"."""
import glob
import json
import os
import sys

import jsonschema

src = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
outdir = sys.argv[1]
with open(os.path.join(src, "schema", "bridgedyn-output.schema.json"), encoding="utf-8") as f:
    schema = json.load(f)
cls = jsonschema.validators.validator_for(schema)
cls.check_schema(schema)
validator = cls(schema)
passed = failed = 0
COMMANDS = ("frequency", "simulate", "design", "codes", "resonance")

def report(ok, what):
    global passed, failed
    print(("PASS: " if ok else "FAIL: ") + what)
    passed += ok
    failed += not ok

def load(name, command):
    path = os.path.join(outdir, f"{name}.{command}.json")
    if not os.path.exists(path):
        report(False, f"{name}.{command}.json written")
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)

# examples/study-*.json are study files (bridgedyn study, its own schema), not bridge inputs
examples = sorted(os.path.basename(p)[:-5] for p in glob.glob(os.path.join(src, "examples", "*.json"))
                  if not os.path.basename(p).startswith("study-"))
report(len(examples) > 0, f"{len(examples)} examples found")
# the 2-D deck examples (examples/decks/NAME.json write OUTDIR/deck-NAME.COMMAND.json)
decks = sorted("deck-" + os.path.basename(p)[:-5]
               for p in glob.glob(os.path.join(src, "examples", "decks", "*.json")))
report(len(decks) > 0, f"{len(decks)} deck examples found")

def check_deck(name, doc):
    """The facts a deck's commands share: the modes (kinds, orders, frequencies,
    shapes) of frequency and design, the design's sweep and simulate's, and the
    governing point of the design = simulate's DAmF point at that speed."""
    f, d, s = doc.get("frequency"), doc.get("design"), doc.get("simulate")
    keys = ("index", "kind", "m", "n", "frequency", "damping_ratio", "shape")
    if f and d:
        fm, dm = f["modes"][:len(d["deck"]["modes"])], d["deck"]["modes"]
        report(len(dm) > 0 and [{k: m.get(k) for k in keys} for m in fm] ==
               [{k: m.get(k) for k in keys} for m in dm] and
               d["frequency"]["frequencies"] == [m["frequency"] for m in dm],
               f"{name}: design lists frequency's deck modes with their kinds")
        ib = d["deck"]["first_bending_mode"] - 1
        report(dm[ib]["kind"] in ("bending", "plate") and d["frequency"]["f1"] == dm[ib]["frequency"] and
               all(m["kind"] != "bending" for m in dm[:ib]),
               f"{name}: design's f1 is the first bending mode")
        report(all(b.get("kind") == dm[b["mode"] - 1]["kind"] for b in d["resonance"]["bands"]),
               f"{name}: resonance rows name the mode's kind")
    if s and d and "simulation" in d:
        per, res = d["simulation"]["deck"]["per_speed"], s["results"]
        moment = d["simulation"]["deck"]["effect"] == "moment"
        same = len(per) == len(res) and all(
            p["speed"] == r["speed"] and p["daf_deflection"] == r["daf_deflection"] and
            p["fdaf_deflection"] == r["fdaf_deflection"] and p["point_deflection"] == r["point_daf"] and
            (not moment or (p["daf_moment"] == r["daf_moment"] and p["point_moment"] == r["point_daf_moment"]))
            for p, r in zip(per, res))
        report(same, f"{name}: design's deck sweep is simulate's")
        report(all(p.get("statistics") == r.get("statistics", p.get("statistics"))
                   for p, r in zip(per, res)),
               f"{name}: design's deck statistics per speed are simulate's")
        report("convergence" in s and s["convergence"] == d["simulation"].get("convergence"),
               f"{name}: design's convergence checks are simulate's")
        g = d["simulation"]["deck"]
        k = [p["speed"] for p in per].index(g["governing_speed"])
        report(g["governing_point"] == (per[k]["point_moment"] if moment else per[k]["point_deflection"]) and
               g["daf_at_governing_point"] == d["simulation"]["daf_mean"] and
               # simulate's max names the moment with both sweeps
               s["max"]["daf_moment"] == g["daf_at_governing_point"] and
               s["max"]["daf_moment"] == max(r["daf_moment"] for r in res),
               f"{name}: the governing point and its DAmF agree with simulate's max")
        report(d["members"]["daf_reaction"] == s["max"]["daf_reaction"] and
               d["members"]["speed_reaction"] == s["max"]["speed_reaction"],
               f"{name}: design's reaction DAF is simulate's largest")
    if s:
        rx = [x for r in s["results"] for x in r["reactions"]]
        report(len(rx) > 0 and all(abs(x["daf"] * x["static_max"] - x["dynamic_max"]) <=
                                   1e-12 * abs(x["dynamic_max"]) and
                                   x["static_min"] <= x["static_max"] for x in rx) and
               all(r["daf_reaction"] == r["reactions"][[x["support"] for x in r["reactions"]]
                                                      .index(r["support_static_reaction"])]["daf"]
                   for r in s["results"]) and
               s["max"]["daf_reaction"] == max(r["daf_reaction"] for r in s["results"]),
               f"{name}: the support reactions, their DAFs and the largest")

for name in examples + decks:
    doc = {}
    for command in COMMANDS:
        d = load(name, command)
        if d is None:
            continue
        doc[command] = d
        errors = sorted(validator.iter_errors(d), key=lambda e: list(e.path))
        report(not errors and d["program"]["command"] == command,
               f"{name}.{command}.json matches the output schema" +
               ("" if not errors else f": {errors[0].json_path}: {errors[0].message[:200]}"))
    if "frequency" in doc and "design" in doc:
        report(doc["frequency"]["cross_checks"] == doc["design"]["frequency"]["cross_checks"],
               f"{name}: frequency and design write the same cross_checks")
    if "codes" in doc and "design" in doc:
        report(doc["codes"].get("codes") == doc["design"]["codes"],
               f"{name}: codes writes the design's code comparison")
    if "resonance" in doc and "design" in doc:
        r, d = doc["resonance"].get("resonance", {}), doc["design"]["resonance"]
        report(all(r.get(k) == d[k] for k in ("bands", "speeds", "alpha", "divine")) and
               r.get("critical") == [] and "simulation" not in doc["resonance"],
               f"{name}: resonance writes the design's rows, without a sweep")
    if ("simulate" in doc and "design" in doc and "statistics" in doc["simulate"]["results"][0]
            and "deck" not in doc["design"].get("simulation", {})):
        sim = doc["simulate"]["results"]
        per = doc["design"]["simulation"]["per_speed"]
        same = len(sim) == len(per) and all(
            s["speed"] == p["speed"] and
            all(s["statistics"][k] == p[k] for k in ("daf_deflection", "daf_moment",
                                                     "fdaf_deflection", "fdaf_moment"))
            for s, p in zip(sim, per))
        report(same, f"{name}: design's per-speed statistics are simulate's")
    if name.startswith("deck-"):
        check_deck(name, doc)
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
