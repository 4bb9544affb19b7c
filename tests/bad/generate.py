#!/usr/bin/env python3
"""Writes the bad-input corpus tests/bad/*.json and its expectations tests/bad/cases.tsv.

Every key found in the examples gets: a wrong type, and by its kind a wrong unit, an
extreme magnitude, a value out of range or an unknown choice; every object an unknown key
and a duplicate key; the required keys go missing; then syntax errors, encodings and
inputs whose work or memory is over the budget.  Each case states a priori what must
happen (exit code, a fragment that the message must hold: the JSON path, or the line of a
syntax error), tests/run_bad.py checks it.  Run from the source tree after changing the
examples or the input format:  python3 tests/bad/generate.py
With --check it writes the corpus into a temporary directory and compares it with tests/bad
(ctest bad_corpus_generated): the committed cases are exactly the generator's.
"""
import filecmp
import glob
import json
import os
import re
import sys
import tempfile

SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(SRC, "tests", "bad")

# The kind of a quantity key by its name: (a value of the wrong unit, an implausible
# magnitude in SI).  Keys not listed here are not quantities.
LENGTH = ("5 kg", 1e300)
KINDS = {
    "spans": LENGTH, "width": LENGTH, "depth": LENGTH, "deck_width": LENGTH,
    "slab_thickness": LENGTH, "girder_depth": LENGTH, "haunch": LENGTH, "offset": LENGTH,
    "approach": LENGTH, "exit": LENGTH, "height": LENGTH, "length": LENGTH,
    "position": LENGTH, "wheel_radius": LENGTH, "spacing": LENGTH, "joint_distance": LENGTH,
    "axle_spacing": LENGTH, "start": LENGTH, "x": LENGTH, "x_cg": LENGTH, "h_cg": LENGTH,
    "output_sections": LENGTH, "tyre_patch": LENGTH,
    "concrete_strength": ("5 m", 1e300),
    "EI": ("5 m", 1e300), "mass_per_length": ("5 m", 1e300),
    "superimposed_dead_load": ("5 m", 1e300),
    "E": ("5 m", 1e300), "E_concrete": ("5 m", 1e300), "E_steel": ("5 m", 1e300),
    "I": ("5 m", 1e300), "girder_I": ("5 m", 1e300), "area": ("5 m", 1e300),
    "girder_area": ("5 m", 1e300),
    "density": ("5 m", 1e300), "concrete_density": ("5 m", 1e300),
    "steel_density": ("5 m", 1e300),
    "load": ("5 m", 1e300), "mass": ("5 m", 1e300), "sprung_mass": ("5 m", 1e300),
    "unsprung_mass": ("5 m", 1e300), "pitch_inertia": ("5 m", 1e300),
    "stiffness": ("5 m", 1e300), "damping": ("5 m", 1e300),
    "suspension_stiffness": ("5 m", 1e300), "suspension_damping": ("5 m", 1e300),
    "tyre_stiffness": ("5 m", 1e300), "tyre_damping": ("5 m", 1e300),
    "frequency": ("5 m", 1e9), "speed": ("5 m", 1e308), "speeds": ("5 m", 1e308),
    "from": ("5 m", 1e308), "to": ("5 m", 1e308), "step": ("5 m", 1e308),
    "rise_time": ("5 m", 1e300), "free_vibration_time": ("5 m", 1e300),
}
# Choices: an unknown value must be refused.
CHOICES = {"type", "model", "units", "supports", "class", "material", "direction", "id",
           "page", "E_rule", "loading"}
# Free text (any string accepted; a number is a wrong type).
TEXT = {"name", "bridge_id", "designer", "checker", "date"}
# Not checked: notes are free, and keys whose wrong value is refused elsewhere.
SKIP = {"description", "comment", "measured"}


def load_examples():
    docs = {}
    for path in sorted(glob.glob(os.path.join(SRC, "examples", "*.json"))):
        if os.path.basename(path).startswith("study-"):
            continue  # study files (bridgedyn study), not bridge inputs
        with open(path, encoding="utf-8") as f:
            docs[os.path.basename(path)[:-5]] = json.load(f)
    return docs


def leaves(j, path, parent=None):
    """(json path, container, key) of every scalar, the first two items of arrays."""
    if isinstance(j, dict):
        for k, v in j.items():
            yield from leaves(v, path + "." + k, (j, k))
    elif isinstance(j, list):
        for i, v in enumerate(j[:2]):
            yield from leaves(v, "%s[%d]" % (path, i), (j, i))
    elif parent:
        yield path, parent[0], parent[1]


def objects(j, path):
    if isinstance(j, dict):
        yield path, j
        for k, v in j.items():
            yield from objects(v, path + "." + k)
    elif isinstance(j, list):
        for i, v in enumerate(j[:1]):
            yield from objects(v, "%s[%d]" % (path, i))


def key_of(path):
    return re.sub(r"\[\d+\]$", "", path).rsplit(".", 1)[-1]


def shape(path):
    return re.sub(r"\[\d+\]", "[]", path)


cases = []  # (name, bytes, command, exit, fragment, why)


def add(name, doc, fragment, why, exit_code=3, command="frequency"):
    data = doc if isinstance(doc, bytes) else json.dumps(doc, indent=1).encode()
    cases.append((name, data, command, exit_code, fragment, why))


def slug(path):
    return re.sub(r"[^a-zA-Z0-9]+", "-", path.strip("$.")).strip("-").lower()


def mutate(doc, path, value):
    """A copy of doc with the leaf at path set to value."""
    d = json.loads(json.dumps(doc))
    cur = d
    parts = re.findall(r"\.([^.\[]+)|\[(\d+)\]", path)
    for i, (k, idx) in enumerate(parts):
        key = k if k else int(idx)
        if i == len(parts) - 1:
            cur[key] = value
        else:
            cur = cur[key]
    return d


def by_key(docs):
    seen = set()
    for ex, doc in docs.items():
        for path, _, _ in leaves(doc, "$"):
            k = key_of(path)
            if k in SKIP or shape(path) in seen:
                continue
            seen.add(shape(path))
            yield ex, doc, path, k


def main():
    docs = load_examples()
    for ex, doc, path, k in by_key(docs):
        s = slug(path)
        fragment = path
        add("type-%s" % s, mutate(doc, path, {"x": 1}), fragment,
            "%s (%s) as an object" % (path, ex))
        if k in KINDS:
            unit, big = KINDS[k]
            add("unit-%s" % s, mutate(doc, path, unit), fragment, "%s: wrong unit" % path)
            add("magnitude-%s" % s, mutate(doc, path, big), fragment,
                "%s: implausible magnitude %g" % (path, big))
        elif k in CHOICES:
            add("choice-%s" % s, mutate(doc, path, "no-such-choice"), fragment,
                "%s: unknown choice" % path)
        elif k in TEXT:
            add("text-%s" % s, mutate(doc, path, 12), fragment, "%s: a number as text" % path)
        else:
            add("range-%s" % s, mutate(doc, path, -1e9), fragment, "%s: out of range" % path)
    # unknown and duplicate keys, per object shape
    seen = set()
    for ex, doc in docs.items():
        for path, obj in objects(doc, "$"):
            if shape(path) in seen or not obj:
                continue
            seen.add(shape(path))
            s = slug(path) or "root"
            bad = json.loads(json.dumps(doc))
            target = bad
            for k, idx in re.findall(r"\.([^.\[]+)|\[(\d+)\]", path):
                target = target[k] if k else target[int(idx)]
            target["no_such_key"] = 1
            add("unknown-key-%s" % s, bad, path.replace("$", "$", 1), "%s: unknown key" % path)
            first = next(iter(obj))
            text = json.dumps(bad).encode()
            marker = b'"no_such_key": 1'
            dup = text.replace(marker, json.dumps(first).encode() + b": " +
                               json.dumps(obj[first]).encode())
            add("duplicate-key-%s" % s, dup, "appears twice", "%s: key '%s' twice" % (path, first))
    # missing required keys
    base = docs["simple-20m-forces"]
    for path in ("$.bridge", "$.bridge.spans", "$.bridge.section", "$.speeds",
                 "$.vehicle", "$.bridge.section.EI", "$.bridge.section.mass_per_length",
                 "$.vehicle.axles", "$.vehicle.axles[0].load"):
        d = json.loads(json.dumps(base))
        parts = re.findall(r"\.([^.\[]+)|\[(\d+)\]", path)
        cur = d
        for k, idx in parts[:-1]:
            cur = cur[k] if k else cur[int(idx)]
        last = parts[-1][0]
        del cur[last]
        parent = path.rsplit(".", 1)[0]
        add("missing-%s" % slug(path), d, last, "%s missing" % path)
    # syntax errors and encodings (the message gives the line, or the reason)
    good = json.dumps(base, indent=1).encode()
    add("syntax-empty", b"", "empty", "empty file")
    add("syntax-blank", b"  \n\n", "line 3", "only white space")
    add("syntax-truncated", good[: len(good) // 2], "line", "truncated in the middle")
    add("syntax-comment", b"// a comment\n" + good, "line 1", "a JavaScript comment")
    add("syntax-single-quotes", good.replace(b'"spans"', b"'spans'"), "line", "single quotes")
    add("syntax-nan-literal", good.replace(b'0.0', b'NaN', 1), "line", "NaN literal")
    add("syntax-infinity", good.replace(b'"20 m/s"', b'1e999'), "$.speeds[0]",
        "1e999 overflows to infinity")
    add("syntax-top-array", b"[" + good + b"]", "$", "top level an array")
    add("syntax-top-string", b'"bridge"', "$", "top level a string")
    add("syntax-garbage-after", good + b"}", "line", "text after the document")
    add("syntax-deep-nesting", b'{"bridge":' + b"[" * 5000 + b"]" * 5000 + b"}", "",
        "5000 nested arrays")
    add("syntax-unterminated-string", good.replace(b'"20 m"', b'"20 m'), "line",
        "unterminated string")
    add("syntax-control-char", good.replace(b'"20 m"', b'"20\x01m"'), "$.bridge.spans[0]",
        "a control character in a string")
    add("encoding-utf16le-bom", b"\xff\xfe" + good.decode().encode("utf-16-le"), "",
        "UTF-16 with a byte-order mark")
    add("encoding-nul-byte", good.replace(b'"20 m"', b'"20\x00m"'), "NUL", "a NUL byte")
    named = dict(base, project={"name": "PLACEHOLDER"})
    text = json.dumps(named, indent=1).encode()
    for name, raw in (("invalid-byte", b"A\xffB"), ("overlong", b"\xc0\xaf"),
                      ("surrogate", b"\xed\xa0\x80"), ("truncated", b"AB\xe2\x82"),
                      ("above-max", b"\xf4\x90\x80\x80"), ("lone-continuation", b"\x80")):
        add("encoding-%s" % name, text.replace(b"PLACEHOLDER", raw), "$.project.name",
            "invalid UTF-8: %s" % name)
    add("encoding-key", text.replace(b'"name"', b'"n\xffame"'), "$.project",
        "invalid UTF-8 in a key")
    # magnitudes of the list (exit 3 with the path, not a numerical failure)
    for name, path, value in (
            ("tiny-span", "$.bridge.spans[0]", "5e-324 m"),
            ("tiny-ei", "$.bridge.section.EI", 1e-300),
            ("huge-axle", "$.vehicle.axles[0].load", 1e308),
            ("huge-speed", "$.speeds[0]", 1e308),
            ("huge-mass", "$.bridge.section.mass_per_length", "1e308 kg/m")):
        add("issue-%s" % name, mutate(base, path, value), path, "%s = %r" % (path, value),
            command="simulate")
    sprung = json.loads(json.dumps(docs["humar1993-sprung-mass"]))
    add("issue-sprung-1e9-hz", mutate(sprung, "$.vehicle.frequency", "1e9 Hz"),
        "$.vehicle.frequency", "a sprung mass of 1e9 Hz", command="simulate")
    truck = docs["truck5-slab15-iso-a"]
    add("issue-approach-4.9e6-m", mutate(truck, "$.road.approach", "4.9e6 m"), "$.road.approach",
        "road.approach 4.9e6 m", command="simulate")
    # the bodies' roll inertias (vehicle.roll_inertia, decks with width)
    gen = docs["general-vehicle"]
    for name, value, why in (("negative", "-5 kg m^2", "a negative roll inertia"),
                             ("unit", "5 m", "a roll inertia in metres"),
                             ("magnitude", 1e300, "an implausible roll inertia"),
                             ("array-length", ["1e4 kg m^2", "1e4 kg m^2"],
                              "two roll inertias for one body"),
                             ("type", {"x": 1}, "a roll inertia as an object")):
        add("roll-inertia-%s" % name, mutate(gen, "$.vehicle.roll_inertia", value),
            "$.vehicle.roll_inertia", why)
    add("roll-inertia-forces", mutate(base, "$.vehicle.roll_inertia", "1e4 kg m^2"),
        "roll_inertia", "a roll inertia on constant forces (no body)")
    # the general layout (and the library files, the same reader): a negative, a zero where
    # it must be positive, a non-finite value, each refused at its own path with its unit
    ranged = [("$.vehicle.bodies[0].mass", "-16400 kg"),
              ("$.vehicle.bodies[0].pitch_inertia", "-6e4 kg m^2"),
              ("$.vehicle.axles[0].x", "-1 m"), ("$.vehicle.axles[1].mass", "-1000 kg"),
              ("$.vehicle.axles[0].suspension.stiffness", "-300 kN/m"),
              ("$.vehicle.axles[0].suspension.damping", "-8 kN s/m"),
              ("$.vehicle.axles[1].suspension.friction", "-1 kN"),
              ("$.vehicle.axles[0].tyre.stiffness", "-1750 kN/m"),
              ("$.vehicle.axles[1].tyre.damping", "-6 kN s/m")]
    for path, value in ranged:
        add("range-negative-%s" % slug(path), mutate(gen, path, value), path,
            "%s negative (%s)" % (path, value))
    for path in ("$.vehicle.axles[0].suspension.stiffness", "$.vehicle.axles[1].tyre.stiffness"):
        add("range-zero-%s" % slug(path), mutate(gen, path, "0 kN/m"), path, "%s zero" % path)
    for path in ("$.vehicle.bodies[0].mass", "$.vehicle.bodies[0].x_cg",
                 "$.vehicle.axles[0].tyre.stiffness"):
        text = json.dumps(mutate(gen, path, 1.5e300)).encode().replace(b"1.5e+300", b"1e999")
        add("nonfinite-%s" % slug(path), text, path, "%s = 1e999 (infinity)" % path)
    loads = mutate(gen, "$.vehicle.axles[0].static_load", "-50 kN")
    add("range-negative-%s" % slug("$.vehicle.axles[0].static_load"),
        mutate(loads, "$.vehicle.axles[1].static_load", "120 kN"),
        "$.vehicle.axles[0].static_load", "a negative static load")
    # work and memory over the budget: refused before the run with the estimate and keys
    add("range-steps-per-crossing-1e8", mutate(base, "$.analysis.steps_per_crossing", 1e8),
        "$.analysis.steps_per_crossing", "analysis.steps_per_crossing 1e8 (the old maximum)")
    many = mutate(base, "$.analysis.steps_per_crossing", 1000000)
    many["speeds"] = {"from": "10 m/s", "to": "40 m/s", "step": "1 m/s"}
    add("work-steps-per-crossing", many, "analysis.steps_per_crossing",
        "analysis.steps_per_crossing 1e6 (the maximum) at 31 speeds", command="simulate")
    add("work-profiles-1000", mutate(truck, "$.road.profiles", 1000), "road.profiles",
        "road.profiles 1000 on the truck example", command="simulate")
    add("range-harmonics-1e6", mutate(truck, "$.road.harmonics", 1000000), "$.road.harmonics",
        "road.harmonics 1e6", command="simulate")
    big = mutate(base, "$.bridge.spans", ["20 m"] * 16)
    big["analysis"]["elements_per_span"] = 1000
    add("memory-16x1000-elements", big, "elements_per_span", "16 spans x 1000 elements", command="simulate")
    big = mutate(base, "$.bridge.spans", ["20 m"] * 16)
    big["analysis"]["sections_per_span"] = 1000
    add("memory-16x1000-sections", big, "sections_per_span", "16 spans x 1000 sections", command="simulate")

    if sys.argv[1:] == ["--check"]:
        sys.exit(check())
    write(OUT)
    print("%d cases" % len(cases))


def write(out):
    """The corpus into out: every case file and cases.tsv (old case files removed)."""
    for old in glob.glob(os.path.join(out, "*.json")):
        os.unlink(old)
    with open(os.path.join(out, "cases.tsv"), "w", encoding="utf-8") as f:
        f.write("# file\tcommand\texit\tmessage fragment\twhat (written by generate.py)\n")
        for name, data, command, code, fragment, why in cases:
            with open(os.path.join(out, name + ".json"), "wb") as g:
                g.write(data)
            f.write("%s.json\t%s\t%d\t%s\t%s\n" % (name, command, code, fragment, why))


def check():
    """0 when tests/bad holds exactly the generated corpus, else 1 with the differences."""
    with tempfile.TemporaryDirectory(prefix="bdbadgen_") as tmp:
        write(tmp)
        ours = sorted(n for n in os.listdir(OUT) if n.endswith(".json") or n == "cases.tsv")
        gen = sorted(os.listdir(tmp))
        bad = ["only in tests/bad: " + n for n in sorted(set(ours) - set(gen))]
        bad += ["not in tests/bad: " + n for n in sorted(set(gen) - set(ours))]
        bad += ["differs: " + n for n in sorted(set(ours) & set(gen))
                if not filecmp.cmp(os.path.join(OUT, n), os.path.join(tmp, n), shallow=False)]
    for line in bad:
        print("FAIL: " + line)
    print("%s: tests/bad and generate.py's %d cases, %d differences%s"
          % ("FAIL" if bad else "PASS", len(cases), len(bad),
             " (run python3 tests/bad/generate.py and commit the result)" if bad else ""))
    return 1 if bad else 0


main()
