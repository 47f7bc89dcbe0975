#!/usr/bin/env python3
"""Generates the bad-input corpus (tests/bad_inputs/): mutated copies of the
bundled examples, one file per case, and manifest.tsv with, per case, the
expected exit status, a fragment the message must contain and the command.
Run from anywhere: python3 tests/bad_inputs/generate.py. The generated files
are committed; the replay test (tests/bad_inputs/bad_inputs_test.cpp) reads
the manifest. Columns: id, exit, fragment, arguments (shell words; {dir} is
this folder, {src} the source tree, {tmp} a scratch folder, {fifo} a FIFO and
{big} a 65 MiB sparse file the test creates), note (free text)."""
import os, re, shutil

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))
cases = []

def example(rel):
    with open(os.path.join(SRC, "examples", rel), "rb") as f:
        return f.read()

def add(kind, name, content, code, fragment, args, note=""):
    sub = os.path.join(HERE, kind)
    os.makedirs(sub, exist_ok=True)
    path = None
    if content is not None:
        if isinstance(content, str):
            content = content.encode("utf-8")
        fname = f"{len(cases):03d}-{name}.yaml"
        path = os.path.join(sub, fname)
        with open(path, "wb") as f:
            f.write(content)
        args = args.replace("FILE", "{dir}/" + kind + "/" + fname)
    cases.append((f"{len(cases):03d}-{kind}-{name}", code, fragment, args, note))

def sub1(text, old, new):
    if isinstance(text, bytes):
        assert old.encode() in text if isinstance(old, str) else old in text, old
        return text.replace(old.encode() if isinstance(old, str) else old,
                            new.encode() if isinstance(new, str) else new, 1)
    assert old in text, old
    return text.replace(old, new, 1)

# ---------------------------------------------------------------- parts
parts = example("parts/geo-bus.yaml")
MP = "massprops FILE"
P_MASS = "mass: 970 kg"
for v, frag in [("1e308", "must not exceed"), ("1e7", "must not exceed"), ("-1", "must be positive"),
                ("0", "must be positive"), (".nan", "not a number"), (".inf", "not a number"), ("1e400", "finite"),
                ("abc", "unit"), ("5 m", "dimension"), ("2e6 kg", "must not exceed"), ("1e-320", "ok"),
                ("'970 kg kg'", "unit"), ("[1, 2]", "single value"), ("{a: 1}", "single value"), ("''", "number")]:
    if frag == "ok":
        add("parts", "mass-" + re.sub(r"\W", "_", v), sub1(parts, P_MASS, "mass: " + v), 0, "mass", MP)
    else:
        add("parts", "mass-" + re.sub(r"\W", "_", v), sub1(parts, P_MASS, "mass: " + v), 2, frag, MP)
P_POS = "position: [0, 0, 800 mm]"
for v, frag in [("[1e308, 0, 0]", "must not exceed"), ("[-1e308, 0, 0.3]", "must not exceed"),
                ("[1e200, 1e200, 1e200]", "must not exceed"), ("[2000, 0, 0]", "must not exceed"),
                ("[2 km, 0, 0]", "must not exceed"), ("[.nan, 0, 0]", "not a number"), ("[0, .inf, 0]", "not a number"),
                ("[0, 0]", "list of 3"), ("[0, 0, 0, 0]", "list of 3"), ("[0, 0, 5 kg]", "dimension"),
                ("0", "list of 3"), ("[a, b, c]", "unit"), ("[0, 0, 1e-400]", "ok"), ("[999, -999, 999]", "ok")]:
    code = 0 if frag == "ok" else 2
    add("parts", "position-" + re.sub(r"\W", "_", v), sub1(parts, P_POS, "position: " + v), code,
        "mass" if code == 0 else frag, MP)
P_SIZE = "size: [602 mm, 151 mm, 1005 mm]"
for v, frag in [("[1e308, 1, 1]", "must not exceed"), ("[1e200, 1e200, 1e200]", "must not exceed"),
                ("[0, 1, 1]", "positive"), ("[-1, 1, 1]", "positive"), ("[1, 1]", "list of 3"),
                ("[1001, 1, 1]", "must not exceed"), ("[1e-300, 1e-300, 1e-300]", "ok")]:
    code = 0 if frag == "ok" else 2
    add("parts", "size-" + re.sub(r"\W", "_", v), sub1(parts, P_SIZE, "size: " + v), code,
        "mass" if code == 0 else frag, MP)
for key, old, vals in [("radius", "radius: 500 mm", ["1e308", "0", "-5", "2 km", ".nan"]),
                       ("height", "height: 954 mm", ["1e308", "0", "1e5"]),
                       ("inner_radius", "inner_radius: 585 mm", ["700 mm", "-1", "600 mm", "1e308"])]:
    for v in vals:
        frag = "must not exceed" if v in ("1e308", "2 km", "1e5") else "not a number" if v == ".nan" else \
            "smaller than radius" if v in ("700 mm", "600 mm") else "negative" if key == "inner_radius" else "positive"
        add("parts", f"{key}-" + re.sub(r"\W", "_", v), sub1(parts, old, f"{key}: {v}"), 2, frag, MP)
P_IN = "inertia: {xx: 0.2 kg*m^2, yy: 0.2 kg*m^2, zz: 0.28 kg*m^2}"
for v, frag in [("{xx: 1e308, yy: 1e308, zz: 1e308}", "must not exceed"),
                ("{xx: 1e13, yy: 1e13, zz: 1e13}", "must not exceed"),
                ("{xx: 1, yy: 1, zz: 3}", "triangle"), ("{xx: -1, yy: 1, zz: 1}", "semi-definite"),
                ("{xx: 1, yy: 1}", "required key"), ("{xx: 1, yy: 1, zz: 1, xw: 0}", "unknown key"),
                ("[[1, 0, 0], [0, 1, 0], [0, 0, 1e308]]", "must not exceed"),
                ("[[1, 2, 0], [0, 1, 0], [0, 0, 1]]", "symmetric"), ("[[1, 0], [0, 1]]", "3x3"),
                ("[[1, 0, 0], [0, 1, 0], [0, 0]]", "row must be"), ("{xx: 1 kg, yy: 1, zz: 1}", "dimension")]:
    add("parts", "inertia-" + re.sub(r"\W", "_", v)[:30], sub1(parts, P_IN, "inertia: " + v), 2, frag, MP)
P_ROT = "rotation: {axis: [1, 1, 0], angle: 45 deg}"
for v, code, frag in [("{axis: [0, 0, 0], angle: 45 deg}", 2, "must not be zero"),
                      ("{axis: [1e308, 1e308, 0], angle: 45 deg}", 0, "mass"),
                      ("{axis: [1e-300, 0, 0], angle: 45 deg}", 2, "must not be zero"),
                      ("{axis: [1, 0, 0], angle: 1e308 deg}", 2, "must not exceed"),
                      ("{axis: [1, 0, 0], angle: 1e5}", 2, "must not exceed"),
                      ("{axis: [.nan, 0, 0], angle: 1}", 2, "not a number"),
                      ("{matrix: [[1e308, 0, 0], [0, 1e308, 0], [0, 0, 1e308]]}", 2, "proper rotation"),
                      ("{matrix: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}", 2, "proper rotation"),
                      ("{matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], angle: 1}", 2, "either matrix"),
                      ("{axis: [1, 0, 0]}", 2, "required key"), ("{axis: [1, 0, 0], angle: 1, spin: 2}", 2, "unknown key")]:
    add("parts", "rotation-" + re.sub(r"\W", "_", v)[:30], sub1(parts, P_ROT, "rotation: " + v), code, frag, MP)
for v, code, frag in [("rotation_deg: 1e308", 2, "must not exceed"), ("rotation_deg: .inf", 2, "not a number"),
                      ("rotation_deg: 3601", 2, "must not exceed"), ("rotation_deg: 720", 0, "mass")]:
    add("parts", "rotdeg-" + re.sub(r"\W", "_", v), sub1(parts, "rotation_deg: 90", v), code, frag, MP)
# names
NAME = "name: oxidiser"
for label, v, frag in [("300-chars", "name: " + "x" * 300, "longer than"), ("65-chars", "name: " + "y" * 65, "longer than"),
                       ("nul", 'name: "oxi\\0diser"', "NUL"), ("tab", 'name: "oxi\\tdiser"', "control"),
                       ("newline", 'name: "oxi\\ndiser"', "control"), ("empty", "name: ''", "empty"),
                       ("list", "name: [a, b]", "single value"), ("duplicate", "name: PLR", "duplicate part name"),
                       ("bell", 'name: "\\a"', "control"), ("esc", 'name: "\\e[31m"', "control")]:
    add("parts", "name-" + label, sub1(parts, NAME, v), 2, frag, MP)
for label, raw in [("latin1", b"oxid\xe9ser"), ("lone-continuation", b"\x80abc"), ("overlong", b"\xc0\xafx"),
                   ("surrogate", b"\xed\xa0\x80x"), ("truncated", b"ab\xe2\x82"), ("too-big", b"\xf5\x80\x80\x80"),
                   ("ff", b"\xff\xfe")]:
    add("parts", "name-utf8-" + label, sub1(parts, b"name: oxidiser", b"name: " + raw), 2, "UTF-8", MP)
add("parts", "name-utf8-valid", sub1(parts, "name: oxidiser", "name: oxydant-é-中"), 2, "only letters", MP)
add("parts", "name-64-chars", sub1(parts, "name: oxidiser", "name: " + "z" * 64), 0, "mass", MP)
# structure
for label, text, frag in [
        ("unknown-top", parts + b"\nextra: 1\n", "unknown key"), ("no-parts", b"description: x\n", "required key"),
        ("empty-parts", b"parts: []\n", "at least one part"), ("parts-map", b"parts: {a: 1}\n", "must be a list"),
        ("top-list", b"- 1\n- 2\n", "map at its top level"), ("empty-file", b"", "map at its top level"),
        ("only-comment", b"# nothing\n", "map at its top level"), ("scalar", b"hello\n", "map at its top level"),
        ("part-scalar", b"parts: [5]\n", "must be a map"),
        ("shape-bad", sub1(parts, "shape: cylinder, mass: 970", "shape: sphere, mass: 970"), "must be one of"),
        ("unknown-part-key", sub1(parts, "name: oxidiser,", "name: oxidiser, colour: red,"), "unknown key"),
        ("dup-key", sub1(parts, "name: oxidiser,", "name: oxidiser, name: ox2,"), "duplicate"),
        ("syntax-bracket", sub1(parts, "position: [0, 0, 800 mm]", "position: [0, 0, 800 mm"), "YAML syntax"),
        ("syntax-indent", parts + b"\n  - bad: [\n", "YAML syntax"),
        ("syntax-tab", b"parts:\n\t- {name: a}\n", "YAML"),
        ("complex-key", b"? [a, b]\n: 1\nparts: []\n", "complex key"),
        ("complex-key-map", b"? {a: 1}\n: 1\n", "complex key"),
        ("complex-key-in-part", sub1(parts, "name: oxidiser,", "? [x, y] : 1, name: oxidiser,"), "complex key"),
        ("null-key", b"~: 1\nparts: []\n", "not null"),
        ("tag-str", sub1(parts, "mass: 970 kg", "mass: !!str 970 kg"), "tags"),
        ("tag-custom", sub1(parts, "mass: 970 kg", "mass: !custom 970"), "tags"),
        ("tag-map", b"parts: !!seq []\n", "tags"),
        ("anchor", sub1(parts, "mass: 970 kg", "mass: &m 970 kg"), "anchors"),
        ("alias", b"a: &x [1, 2]\nparts: *x\n", "anchors"),
        ("alias-only", sub1(parts, "mass: 970 kg", "mass: *m"), "alias"),
        ("billion-laughs", b"a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
                           b"c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n", "anchors"),
        ("two-documents", parts + b"\n---\nparts: []\n", "one YAML document"),
        ("deep-nesting", b"parts: " + b"[" * 200 + b"]" * 200 + b"\n", "nest deeper"),
        ("deep-maps", b"parts: " + b"{a: " * 100 + b"1" + b"}" * 100 + b"\n", "nest deeper"),
        ("long-scalar", sub1(parts, "name: oxidiser", "name: " + "w" * 5000), "longer than"),
        ("nul-raw", sub1(parts, b"name: oxidiser", b"name: oxi\x00diser"), "control characters"),
        ("binary-junk", bytes(range(256)) * 4, "control characters"),
        ("utf16-bom", "parts: []\n".encode("utf-16"), "control characters"),
        ("utf8-bom", b"\xef\xbb\xbfparts: []\n", "at least one part"),
        ("merge-key", b"base: &b {mass: 1}\nparts: [{<<: *b, name: a}]\n", "anchors"),
        ("non-utf8-key", b"parts: []\nk\xe9y: 1\n", "UTF-8"),
        ("directive", b"%YAML 1.2\n---\nparts: []\n", "at least one part"),
        ("flow-in-key", b"{a: 1}: 2\n", "complex key"),
        # yaml-cpp 0.7 looped without end on these (found by fuzzing)
        ("fuzz-nul-after-comment", b", #\x00\x86A", "control characters"), ("fuzz-stray-comma", b",arts:", "outside a flow"),
        ("stray-comma-after-map", b"{parts: []} ,", "outside a flow"), ("stray-comma-after-list", b"[a]\n,", "outside a flow"),
        ("stray-comma-second-doc", b"parts: []\n---\n,", "outside a flow"), ("tab-ok-in-comment", b"#\tx\nparts: []\n", "at least one part"),
        ("del-byte", b"parts: [\x7f]\n", "control characters"), ("escape-byte", b"parts: []\n\x1b[31m\n", "control characters")]:
    add("parts", label, text, 2, frag, MP)
add("parts", "huge-part-count-ok", b"parts:\n" + b"".join(
    f"  - {{name: p{i}, shape: point, mass: 1, position: [{i % 10}, 0, 0]}}\n".encode() for i in range(2000)), 0,
    "mass", MP)
# files and options
for label, args, code, frag in [
        ("dev-zero", "massprops /dev/zero", 2, "regular file"), ("dev-urandom", "massprops /dev/urandom", 2, "regular file"),
        ("dev-null", "massprops /dev/null", 2, "regular file"), ("fifo", "massprops {fifo}", 2, "regular file"),
        ("directory", "massprops {dir}", 2, "folder"), ("missing", "massprops {dir}/no-such-file.yaml", 2, "cannot open"),
        ("big-file", "massprops {big}", 2, "larger than"), ("stdin-dash", "massprops -", 2, "cannot open"),
        ("format-bad", "massprops {src}/examples/parts/geo-bus.yaml --format xml", 2, "format"),
        ("out-in-missing-dir", "massprops {src}/examples/parts/geo-bus.yaml --out {tmp}/no/such/dir/x.json", 2, "cannot write"),
        ("out-is-dir", "massprops {src}/examples/parts/geo-bus.yaml --out {tmp}", 2, "cannot write"),
        ("no-file", "massprops", 2, "PARTS"), ("extra-arg", "massprops a.yaml b.yaml", 2, "not expected"),
        ("format-table-ok", "massprops {src}/examples/parts/geo-bus.yaml --format table", 0, "inertia")]:
    add("parts", label, None, code, frag, args)

# ---------------------------------------------------------------- thrusters
ref_full = example("thrusters/reference-6.yaml")
# The cases below were made before the example gained its mass_properties
# block (for `thrusters simulate`); without it, their CoM cases test the CoM
# rules, not the agreement with mass_properties' CoM.
MP_BLOCK = re.search(rb"# Study T's satellite.*\n#.*\nmass_properties:\n(  .*\n)+", ref_full).group(0)
ref = ref_full.replace(MP_BLOCK, b"", 1)
geo = example("thrusters/geo-12.yaml")
geo = re.sub(rb"# Study T's satellite.*\n#.*\nmass_properties:\n(  .*\n)+", b"", geo, count=1)
AN = "thrusters analyze FILE"
for v, code, frag in [("[1e308, 0, 0]", 2, "must not exceed"), ("[1e100, 0, 0]", 2, "must not exceed"),
                      ("[1e30, 0, 0]", 2, "must not exceed"), ("[100, 0, 0]", 2, "outside the 2 x 2 x 2 m body box"),
                      ("[2.5, 0, 0]", 2, "outside"), ("[1.9, 0, 0]", 0, "e_min"), ("[0, 0, 1.5]", 0, "e_min"),
                      ("[.nan, 0, 0]", 2, "not a number"), ("[0, 0]", 2, "list of 3"), ("[]", 2, "non-empty list"),
                      ("[[0, 0, 0], [100, 0, 0]]", 2, "outside"), ("[[0, 0, 0], [0, 0]]", 2, "list of 3"),
                      ("5", 2, "point"), ("[0, 0, 1 kg]", 2, "dimension")]:
    add("thrusters", "com-" + re.sub(r"\W", "_", v), sub1(ref, "com: [0, 0, 0]", "com: " + v), code, frag, AN)
T1 = "{name: T1, position: [-1, -1, 1], direction: [0, 1, 0]}"
for v, code, frag in [("{name: T1, position: [1e200, -1, 1], direction: [0, 1, 0]}", 2, "must not exceed"),
                      ("{name: T1, position: [-1e308, -1, 1], direction: [0, 1, 0]}", 2, "must not exceed"),
                      ("{name: T1, position: [-5, -1, 1], direction: [0, 1, 0]}", 2, "outside the"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1e308, 1e308]}", 0, "e_min"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1e-308, 0]}", 2, "zero-length"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 0, 0]}", 2, "zero-length"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, .nan, 0]}", 2, "not a number"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0, 0]}", 2, "list of 3"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1 m, 0]}", 2, "dimension"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], alpha: 1}", 2, "either direction"),
                      ("{name: T1, position: [-1, -1, 1], alpha: 10 deg}", 2, "together"),
                      ("{name: T1, position: [-1, -1, 1], alpha: 1e308, beta: 0}", 2, "must not exceed"),
                      ("{name: T1, position: [-1, -1, 1]}", 2, "needs `direction`"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], max_thrust: 1e308}", 2, "must not exceed"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], max_thrust: 2e6}", 2, "must not exceed"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], max_thrust: 0}", 2, "positive"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], max_thrust: -1}", 2, "positive"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], max_thrust: 1e-300}", 0, "e_min"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], max_thrust: 5 kg}", 2, "dimension"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], min_on_time: 1e308}", 2, "must not exceed"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], min_on_time: -1 ms}", 2, "negative"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], mass_flow: 0}", 2, "positive"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], mass_flow: 1e308}", 2, "must not exceed"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], isp: 1e308}", 2, "must not exceed"),
                      ("{name: T1, position: [-1, -1, 1], direction: [0, 1, 0], colour: red}", 2, "unknown key"),
                      ("{name: " + "T" * 300 + ", position: [-1, -1, 1], direction: [0, 1, 0]}", 2, "longer than"),
                      ('{name: "T\\0", position: [-1, -1, 1], direction: [0, 1, 0]}', 2, "NUL"),
                      ("{name: T2, position: [-1, -1, 1], direction: [0, 1, 0]}", 2, "duplicate thruster"),
                      ("{name: '', position: [-1, -1, 1], direction: [0, 1, 0]}", 2, "empty"),
                      ("{position: [-1, -1, 1], direction: [0, 1, 0]}", 2, "required key")]:
    add("thrusters", "t1-" + re.sub(r"\W", "_", v[30:])[:40], sub1(ref, T1, v), code, frag, AN)
add("thrusters", "name-latin1", sub1(ref, b"{name: T1,", b"{name: T\xe91,"), 2, "UTF-8", AN)
add("thrusters", "name-nul-raw", sub1(ref, b"{name: T1,", b"{name: T\x001,"), 2, "control characters", AN)
for old, v, code, frag in [("size: [2 m, 2 m, 2 m]", "size: [1e308, 2, 2]", 2, "must not exceed"),
                           ("size: [2 m, 2 m, 2 m]", "size: [0, 2, 2]", 2, "positive"),
                           ("size: [2 m, 2 m, 2 m]", "size: [2 km, 2 m, 2 m]", 2, "must not exceed"),
                           ("frame_origin: body_centre", "frame_origin: corner", 2, "must be one of"),
                           ("period: 0.2 s", "period: 1e308", 2, "must not exceed"),
                           ("period: 0.2 s", "period: 0", 2, "positive"),
                           ("gain: 600", "gain: 1e308", 2, "must not exceed"),
                           ("gain: 600", "gain: -600", 2, "positive"),
                           ("plume_half_angle: 15 deg", "plume_half_angle: 90 deg", 2, "[0, 90)"),
                           ("plume_half_angle: 15 deg", "plume_half_angle: 1e308 deg", 2, "must not exceed"),
                           ("plume_half_angle: 15 deg", "plume_half_angle: -1 deg", 2, "[0, 90)"),
                           ("plume_half_angle: 15 deg", "plume_half_angle: 15 m", 2, "dimension"),
                           ("max_thrust: 10 N", "max_thrust: 1e308 N", 2, "must not exceed"),
                           ("max_thrust: 10 N", "max_thrust: 1e300 kN", 2, "must not exceed"),
                           ("mass_flow: 3.5 g/s", "mass_flow: 1e-308 g/s", 2, "gives an Isp"),
                           ("min_on_time: 3 ms", "min_on_time: .inf", 2, "not a number"),
                           ("thruster_defaults:", "thruster_defaults:\n  isp: 2800\n", 2, "either isp"),
                           ("center: [0, 3.5, 0]", "center: [0, 1e308, 0]", 2, "must not exceed"),
                           ("half_edge_u: [0, 2.5, 0]", "half_edge_u: [0, 0, 0]", 2, "zero-length"),
                           ("half_edge_u: [0, 2.5, 0]", "half_edge_u: [0, 0, 2]", 2, "parallel"),
                           ("half_edge_u: [0, 2.5, 0]", "half_edge_u: [0, 1e-200, 0]", 2, "zero-length"),
                           ("{name: south_array,", "{name: north_array,", 2, "duplicate appendage"),
                           ("{name: south_array,", "{name: " + "s" * 100 + ",", 2, "longer than"),
                           ("name: reference-6", "name: [a]", 2, "single value"),
                           ("name: reference-6", "nam: x", 2, "unknown key"),
                           ("com: [0, 0, 0]", "com: &c [0, 0, 0]", 2, "anchors"),
                           ("com: [0, 0, 0]", "? [0, 0]\n: 1\ncom: [0, 0, 0]", 2, "complex key"),
                           ("com: [0, 0, 0]", "com: !!seq [0, 0, 0]", 2, "tags")]:
    add("thrusters", "cfg-" + re.sub(r"\W", "_", v)[:40], sub1(ref, old, v), code, frag, AN)
many = sub1(ref, "appendages:", "  " + "\n  ".join(
    f"- {{name: X{i}, position: [0, 0, 1], direction: [1, 0, 0]}}" for i in range(30)) + "\nappendages:")
add("thrusters", "thirty-six-thrusters", many, 2, "at most 32 thrusters", AN)
add("thrusters", "no-thrusters", sub1(ref, "thrusters:\n", "thrusters: []\nx_thrusters:\n"), 2, "unknown key", AN)
add("thrusters", "geo12-com-far", sub1(geo, "com:", "com_x: 1\ncom:"), 2, "unknown key", AN)
for label, args, code, frag in [
        ("analyze-dev-zero", "thrusters analyze /dev/zero", 2, "regular file"),
        ("analyze-dev-urandom", "thrusters analyze /dev/urandom", 2, "regular file"),
        ("analyze-fifo", "thrusters analyze {fifo}", 2, "regular file"),
        ("analyze-dir", "thrusters analyze {dir}", 2, "folder"),
        ("analyze-big", "thrusters analyze {big}", 2, "larger than"),
        ("analyze-missing", "thrusters analyze {dir}/none.yaml", 2, "cannot open"),
        ("analyze-format", "thrusters analyze {src}/examples/thrusters/reference-6.yaml --format pdf", 2, "format"),
        ("analyze-svg-bad-dir", "thrusters analyze {src}/examples/thrusters/reference-6.yaml --svg {tmp}/no/dir/x.svg", 2, "cannot write"),
        ("analyze-table-ok", "thrusters analyze {src}/examples/thrusters/geo-12.yaml --format table", 0, "e_min"),
        ("no-subcommand", "thrusters", 2, "subcommand")]:
    add("thrusters", label, None, code, frag, args)
R6 = "{src}/examples/thrusters/reference-6.yaml"
AL = "thrusters allocate " + R6
for method in ["pinv", "redistributed", "lp --lp-solver fast", "lp --lp-solver clp"]:
    m = method.replace(" --lp-solver ", "-")
    # Beyond the 1e9 N*m bound: refused where read. Within it: a defined answer.
    for torque in ["1e300,-1e300,1e300", "1e155,0,0", "1e100,0,0", "1e30,1e30,1e30", "-1.7e308,1.7e308,-1.7e308",
                   "1.000001e9,0,0"]:
        add("allocate", f"{m}-{torque.replace(',', '_')}", None, 2, "must not exceed",
            f"{AL} --torque={torque} --method {method}")
    for torque, status in [("1e9,-1e9,1e9", "unattainable"), ("1e6,0,0", "unattainable"), ("100,0,0", "unattainable"),
                           ("5e-324,0,0", "exact"), ("1e-300,-1e-300,0", "exact"), ("0,0,0", "exact"),
                           ("1,0,0", "exact")]:
        if method == "pinv" and torque in ("100,0,0", "1,0,0"):
            status = "approximate"  # pinv does not decide attainability below the far-demand scale
        add("allocate", f"{m}-{torque.replace(',', '_')}", None, 0, status, f"{AL} --torque={torque} --method {method}")
for label, torque, frag in [("nan", "nan,0,0", "not a finite"), ("inf", "inf,0,0", "not a finite"),
                            ("1e400", "1e400,0,0", "not a finite"), ("two", "1,2", "three numbers"),
                            ("four", "1,2,3,4", "three numbers"), ("letters", "a,b,c", "not a finite"),
                            ("empty", ",,", "not a finite"), ("unit", "'1 N*m,0,0'", "not a finite"), ("huge", "1e300,0,0", "must not exceed"),
                            ("hex-ok", "0x10,0,0", "OK"), ("spaces", "' 1, 2, 3'", "OK")]:
    code = 0 if frag == "OK" else 2
    add("allocate", "torque-" + label, None, code, "exact" if code == 0 else frag,
        f"{AL} --torque={torque}")
for label, opt, frag in [("method", "--method magic", "method"), ("solver", "--lp-solver gurobi", "lp-solver"),
                         ("policy", "--min-on-time never", "min-on-time"), ("com-5", "--com 5", "--com 5"),
                         ("com-neg", "--com -1", "--com"), ("com-text", "--com x", "com"),
                         ("com-huge", "--com 99999999999999", "com"), ("no-torque", "", "torque")]:
    add("allocate", "opt-" + label, None, 2, frag, f"{AL} {opt}" + ("" if label == "no-torque" else " --torque 1,0,0")
        if label != "no-torque" else f"{AL}")
add("allocate", "config-dev-zero", None, 2, "regular file", "thrusters allocate /dev/zero --torque 1,0,0")
add("allocate", "config-com-far", sub1(ref, "com: [0, 0, 0]", "com: [1e308, 0, 0]"), 2, "must not exceed",
    "thrusters allocate FILE --torque 1,0,0 --method lp --lp-solver clp")
add("allocate", "config-com-second-far", sub1(ref, "com: [0, 0, 0]", "com: [[0, 0, 0], [0, 0, 50]]"), 2, "outside",
    "thrusters allocate FILE --torque 1,0,0 --com 1")
for policy in ["drop", "round_up", "carry"]:
    add("allocate", "policy-" + policy + "-at-bound", None, 0, "unattainable",
        f"{AL} --torque=1e9,1e9,-1e9 --min-on-time {policy}")

# ---------------------------------------------------------------- layout (optimize: rejected inputs only)
deck = example("layout/small-deck.yaml")
OPT = "layout optimize FILE --out {tmp}/opt --quiet --runs 1"
for old, v, frag in [
        ("face: deck\n", "face: " + "f" * 300 + "\n", "longer than"),
        ("face: deck\n", 'face: "de\\0ck"\n', "NUL"),
        ("face: deck\n", "face: de/ck\n", "only letters"),
        ("face: deck\n", "face: 'de ck'\n", "only letters"),
        ("face: deck\n", 'face: "de\\tck"\n', "control"),
        ("face: deck\n", "face: ''\n", "empty"),
        ("position: [0, 0, 0.3]", "position: [-1e308, 0, 0.3]", "must not exceed"),
        ("position: [0, 0, 0.3]", "position: [0, 0, 1e200]", "must not exceed"),
        ("mass: 300,", "mass: 1e308,", "must not exceed"),
        ("radius: 0.4,", "radius: 1e308,", "must not exceed"),
        ("z: 0.9", "z: 1e308", "must not exceed"),
        ("z: 0.9", "z: .nan", "not a number"),
        ("size: [1200 mm, 1000 mm]", "size: [1e308, 1000 mm]", "must not exceed"),
        ("size: [1200 mm, 1000 mm]", "size: [0, 1000 mm]", "positive"),
        ("size: [1200 mm, 1000 mm]", "size: [1200 mm]", "list of 2"),
        ("radius: 250 mm, center: [0, 0]", "radius: 1e308, center: [0, 0]", "must not exceed"),
        ("radius: 250 mm, center: [0, 0]", "radius: 250 mm, center: [1e308, 0]", "must not exceed"),
        ("mass: 17.5 kg", "mass: 1e308 kg", "must not exceed"),
        ("mass: 17.5 kg", "mass: -17.5 kg", "positive"),
        ("radius: 173 mm", "radius: 1e308 mm", "must not exceed"),
        ("height: 125 mm", "height: 0", "positive"),
        ("position: [450 mm, -380 mm]", "position: [1e308, -380 mm]", "must not exceed"),
        ("position: [450 mm, -380 mm]", "position: [450 mm]", "list of 2"),
        ("fixed: true", "fixed: maybe", "true or false"),
        ("{name: OBC,", "{name: " + "o" * 300 + ",", "longer than"),
        ("{name: OBC,", '{name: "O\\0BC",', "NUL"),
        ("{name: OBC,", "{name: BAT1,", "duplicate component"),
        ("{a: PCU, b: BAT1", "{a: PCU, b: PCU", "two different"),
        ("{a: PCU, b: BAT1", "{a: PCU, b: NOPE", "no component"),
        ("far: [{a: BAT1", "far: [{a: " + "b" * 300, "no component"),
        ("tolerance: [5 mm, 5 mm]", "tolerance: [1e308, 5 mm]", "must not exceed"),
        ("tolerance: [5 mm, 5 mm]", "tolerance: [-5 mm, 5 mm]", "negative"),
        ("expected: [0, 0]", "expected: [1e308, 0]", "must not exceed"),
        ("distance: 450 mm", "distance: 1e308", "must not exceed"),
        ("distance: 450 mm", "distance: 0", "positive"),
        ("objective: products", "objective: beauty", "must be one of"),
        ("objective: products", "objective: {products: -1}", "negative"),
        ("objective: products", "objective: {products: 0, moments: 0}", "at least one weight"),
        ("objective: products", "objective: {products: .nan}", "must be a number"),
        ("objective: products", "objectiv: products", "unknown key"),
        ("seed: 1", "seed: -1", "negative"),
        ("seed: 1", "seed: 1.5", "whole number"),
        ("seed: 1", "seed: 1e300", "whole number"),
        ("iterations: 200", "iterations: 1e12", "must lie in"),
        ("patience: 40", "patience: 0", "must lie in"),
        ("circle_accuracy: 10 mm", "circle_accuracy: 0", "positive"),
        ("circle_accuracy: 10 mm", "circle_accuracy: 1e308", "must not exceed"),
        ("circle_accuracy: 10 mm", "circle_accuracy: -1 mm", "positive"),
        ("circle_accuracy: 10 mm", "circle_accuracy: 10 kg", "dimension"),
        ("patience: 40", "patience: 40\n  penalty_growth: 0.5", "greater than 1"),
        ("patience: 40", "patience: 40\n  penalty_start: 10\n  penalty_max: 1", "below penalty_start"),
        ("patience: 40", "patience: 40\n  colour: red", "unknown key"),
        ("near: [{a: PCU", "near: &n [{a: PCU", "anchors"),
        ("objective: products", "? [objective]\n: products", "complex key"),
        ("objective: products", "objective: !!str products", "tags"),
        ("description: \"small deck, 5 components\"", "description: \"small deck\\0\"", "NUL"),
        ("side: above", "side: sideways", "must be one of"),
        ("outline: {shape: rectangle, size: [1200 mm, 1000 mm]}", "outline: {shape: hexagon}", "must be one of"),
        ("outline: {shape: rectangle, size: [1200 mm, 1000 mm]}",
         "outline: {shape: rectangle, size: [1200 mm, 1000 mm], rotation_deg: 1e308}", "must not exceed")]:
    add("layout", "opt-" + re.sub(r"\W", "_", v)[:40], sub1(deck, old, v), 2, frag, OPT)
add("layout", "opt-name-latin1", sub1(deck, b"{name: OBC,", b"{name: \xd6BC,"), 2, "UTF-8", OPT)
add("layout", "opt-face-latin1", sub1(deck, b"face: deck\n", b"face: d\xe9ck\n"), 2, "UTF-8", OPT)
for label, args, code, frag in [
        ("opt-dev-zero", "layout optimize /dev/zero --out {tmp}/o", 2, "regular file"),
        ("opt-dev-urandom", "layout optimize /dev/urandom --out {tmp}/o", 2, "regular file"),
        ("opt-fifo", "layout optimize {fifo} --out {tmp}/o", 2, "regular file"),
        ("opt-dir", "layout optimize {dir} --out {tmp}/o", 2, "folder"),
        ("opt-big", "layout optimize {big} --out {tmp}/o", 2, "larger than"),
        ("opt-runs-0", "layout optimize {src}/examples/layout/small-deck.yaml --runs 0", 2, "runs"),
        ("opt-runs-huge", "layout optimize {src}/examples/layout/small-deck.yaml --runs 100000", 2, "runs"),
        ("opt-seed-neg", "layout optimize {src}/examples/layout/small-deck.yaml --seed -1", 2, "seed"),
        ("opt-seed-text", "layout optimize {src}/examples/layout/small-deck.yaml --seed abc", 2, "seed"),
        ("check-dev-zero", "layout check /dev/zero", 2, "regular file"),
        ("check-dev-urandom", "layout check /dev/urandom", 2, "regular file"),
        ("check-fifo", "layout check {fifo}", 2, "regular file"),
        ("check-dir", "layout check {dir}", 2, "folder"),
        ("check-big", "layout check {big}", 2, "larger than"),
        ("check-missing", "layout check {dir}/none.json", 2, "cannot open"),
        ("no-subcommand", "layout", 2, "subcommand"), ("unknown-command", "frobnicate", 2, "subcommand")]:
    add("layout", label, None, code, frag, args)

# ---------------------------------------------------------------- result.json (layout check)
base = open(os.path.join(HERE, "result-base.json"), "rb").read()
CHK = "layout check FILE"
def jsub(old, new, code, frag, label, note=""):
    add("result", label, sub1(base, old, new), code, frag, CHK, note)
jsub('"format": "satlayout-layout-result-1",', '', 2, "format", "format-removed")
jsub('"feasible": true', '"feasible": "yes"', 2, "true or false", "feasible-yes")
jsub('"feasible": true', '"feasible": 1', 2, "true or false", "feasible-number")
jsub('"feasible": true', '"feasible": [true]', 2, "true or false", "feasible-list")
add("result", "mass-changed", re.sub(rb'("mass_properties": \{(?:[^{}]|\[[^\]]*\])*?"mass": )[0-9.e+-]+', rb'\g<1>1.0', base, count=1), 3,
    "mass", CHK)
add("result", "all-constraints-violated", base.replace(b'"satisfied": true', b'"satisfied": false'), 3, "satisfied",
    CHK)
add("result", "objective-changed", re.sub(rb'^(  "objective": )[0-9.e+-]+', rb'\g<1>123.0', base, count=1, flags=re.M),
    3, "objective", CHK)
for label, pat, new, code, frag in [
        ("position-1e308", rb'("position": \[\s*)[-0-9.e+]+', rb'\g<1>1e308', 2, "must not exceed"),
        ("position-nan", rb'("position": \[\s*)[-0-9.e+]+', rb'\g<1>.nan', 2, "must be JSON"),
        ("position-string", rb'("position": \[\s*)[-0-9.e+]+', rb'\g<1>"left"', 2, "unit"),
        ("mass-component-1e308", rb'("mass": )[0-9.e+-]+(,\s*"face")', rb'\g<1>1e308\2', 2, "must not exceed"),
        ("z-1e308", rb'("z": )[-0-9.e+]+', rb'\g<1>1e308', 2, "must not exceed")]:
    new_text, n = re.subn(pat, new, base, count=1)
    if n:
        add("result", label, new_text, code, frag, CHK)
for label, text, frag in [("truncated", base[: len(base) // 2], "YAML syntax"), ("empty", b"", "map at its top"),
                          ("array", b"[1, 2, 3]", "map at its top"), ("null", b"null", "map at its top"),
                          ("number", b"42", "map at its top"),
                          ("non-utf8", sub1(base, b'"deck"', b'"d\xe9ck"'), "UTF-8"),
                          ("nul-escape", sub1(base, b'"deck"', b'"de\\u0000ck"'), "NUL"),
                          ("long-face", sub1(base, b'"deck"', b'"' + b"d" * 300 + b'"'), "no domain"),
                          ("unknown-key", sub1(base, b'{', b'{"hacked": 1,'), "unknown key"),
                          ("dup-key", sub1(base, b'{', b'{"format": "x",'), "duplicate"),
                          ("deep", b'{"a": ' + b"[" * 300 + b"]" * 300 + b"}", "nest deeper")]:
    add("result", label, text, 2, frag, CHK)

# ---------------------------------------------------------------- mass-properties file of a thruster file
# (appended: earlier ids stay stable). The JSON file goes through core/input_file.
MP_ONLY = re.search(rb"mass_properties:\n(  .*\n)+", ref_full).group(0).decode()
MPF = "mass_properties: {file: %s}\n"
for label, target, frag in [("dir", ".", "folder"), ("dev-zero", "/dev/zero", "regular file"),
                            ("missing", "none.json", "cannot open")]:
    add("thrusters", "massfile-" + label, sub1(ref_full, MP_ONLY, MPF % target), 2, frag, AN)
for label, body, frag in [("mass-1e308", '{"mass": 1e308, "com": [0, 0, 0], "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}', "must not exceed"),
                          ("com-1e200", '{"mass": 10, "com": [1e200, 0, 0], "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}', "must not exceed"),
                          ("not-json", 'mass: 1', "JSON object")]:
    jpath = os.path.join(HERE, "thrusters", f"massfile-{label}.json")
    with open(jpath, "w") as f:
        f.write(body + "\n")
    add("thrusters", "massfile-" + label, sub1(ref_full, MP_ONLY, MPF % os.path.basename(jpath)), 2, frag, AN)

# ---------------------------------------------------------------- manoeuvre, thruster design, bus design, mission
# (appended: earlier ids stay stable). Mostly what the JSON Schemas catch too
# (tests/schema/bad_inputs.tsv says which); every case is read and refused
# before anything runs. Paths to other examples are rewritten relative to
# this folder's subfolders.
slew = example("maneuvers/slew-5deg.yaml")
SIM = "thrusters simulate {src}/examples/thrusters/reference-6.yaml FILE --out {tmp}/sim --quiet"
for old, new, frag in [
        ("settling_band: 0.1 deg", "settling_band: 0.1 kg", "dimension"),
        ("settling_band: 0.1 deg", "settling_band: -1", "must be positive"),
        ("settling_band: 0.1 deg", "settle_band: 0.1 deg", "unknown key"),
        ("preset: study_t", "preset: study_x", "must be one of"),
        ("damping_ratio: 0.7", "damping_ratio: -0.7", "must not be negative"),
        ("allocation: redistributed", "allocation: magic", "must be one of"),
        ("min_on_time: drop", "min_on_time: never", "must be one of"),
        ("{type: hold, duration: 60 s,", "{type: wait, duration: 60 s,", "must be one of"),
        ("{type: hold, duration: 60 s,", "{type: hold, duration: 60 N,", "dimension"),
        ("{type: hold, duration: 60 s,", "{type: hold,", "required key"),
        ("rates: [0, 0, 0]", "rates: [0, 0]", "list of 3"),
        ("rates: [0, 0, 0]", "rates: [0, 0, 1 m]", "dimension"),
        ("attitude: {euler_deg: [0, 0, 0],", "attitude: {euler_deg: [0, 0],", "three angles"),
        ("attitude: {euler_deg: [0, 0, 0], sequence: ZYX}", "attitude: {euler_deg: [0, 0, 0], sequence: ZZY}", "no two neighbours"),
        ("attitude: {euler_deg: [0, 0, 0], sequence: ZYX}", "attitude: {quaternion: [1, 0, 0]}", "[w, x, y, z]"),
        ("settling_band: 0.1 deg", "settling_band: 0.1 deg\nmonte_carlo: {inertia: 0.5}", "[0, 0.3)"),
        ("settling_band: 0.1 deg", "settling_band: 0.1 deg\nmonte_carlo: {thrust: -0.1}", "[0, 0.3)"),
        ("settling_band: 0.1 deg", "settling_band: 0.1 deg\ndisturbances: {solar_pressure: {reflectivity: 2}}", "[0, 1]"),
        ("settling_band: 0.1 deg", "settling_band: 0.1 deg\ndisturbances: {gravity_gradient: perhaps}", "true or false"),
        ("settling_band: 0.1 deg", "settling_band: 0.1 deg\ndisturbances: {thruster_errors: [{name: T1, thrust_error: -2}]}",
         "above -1"),
        ("settling_band: 0.1 deg", "settling_band: 0.1 deg\ndisturbances: {solar_pressure: {sun_declination: 40 deg}}",
         "23.5"),
        ("settling_band: 0.1 deg", "settling_band: 0.1 deg\ndisturbances: {thruster_errors: [{name: T9}]}", "no thruster"),
        ("settling_band: 0.1 deg", "settling_band: 0.1 deg\nintegration_step: 0", "must be positive"),
        ("  preset: study_t", "  natural_frequency: 0.1\n  preset: study_t", "exactly one"),
        ("  preset: study_t", "  proportional_gain: [600, -1, 600]", "positive on every axis")]:
    add("maneuver", re.sub(r"\W", "_", new)[:40], sub1(slew, old, new), 2, frag, SIM)

design = sub1(sub1(example("thrusters/study-t.yaml"), "initial: [reference-6.yaml]",
                   "initial: [../../../examples/thrusters/reference-6.yaml]"),
              "reference: reference-6.yaml", "reference: ../../../examples/thrusters/reference-6.yaml")
OPT_T = "thrusters optimize FILE --out {tmp}/thr --quiet"
for old, new, frag in [
        ("thrusters: 6", "thrusters: 40", "1..32"), ("thrusters: 6", "thrusters: 6.5", "whole number"),
        ("thrusters: 6", "thrusters: 5", "even"),
        ("faces: any", "faces: up", "must be one of"), ("faces: any", "faces: []", "non-empty list"),
        ("max_exhaust_angle: 90 deg", "max_exhaust_angle: 2", "[0, 90] deg"),
        ("max_exhaust_angle: 90 deg", "max_exhaust_angle: 120 deg", "[0, 90] deg"),
        ("symmetry: z", "symmetry: w", "must be one of"), ("objective: study", "objective: cost", "must be one of"),
        ("study_weights: {k1: 100,", "study_weights: {k4: 100,", "unknown key"),
        ("axes_and_diagonals: 5 N*m", "axes_and_diagonals: -5", "positive torque"),
        ("axes_and_diagonals: 5 N*m", "axes_and_diagonals: 5 N", "dimension"),
        ("algorithm: de", "algorithm: sgd", "must be one of"), ("population: 50", "population: 2", "5..100000"),
        ("threads: 1", "threads: 0", "1..256"), ("polish: true", "polish: sure", "true or false"),
        ("seed: 1,", "seed: -3,", "non-negative"), ("edge_margin: 0 m", "edge_margin: 1.5 m", "half the shortest"),
        ("  min_on_time: 3 ms", "  min_on_time: -0.003", "must not be negative"),
        ("design:\n  thrusters: 6", "designs:\n  thrusters: 6", "unknown key"),
        ("allocation: redistributed", "allocation: greedy", "must be one of"),
        ("size: [2 m, 2 m, 2 m]", "size: [2 m, 2 m]", "list of 3"),
        ("frame_origin: body_centre", "frame_origin: top", "must be one of")]:
    add("design", re.sub(r"\W", "_", new)[:40], sub1(design, old, new), 2, frag, OPT_T)

bus_file = example("layout/geo-comsat.yaml")
BUS = "layout design FILE --out {tmp}/bus --quiet --runs 1"
for old, new, frag in [
        ("capacity: 2600 kg", "capacity: 2600 N", "dimension"), ("capacity: 2600 kg", "capacity: -5", "must be positive"),
        ("mass_margin: 0.05", "mass_margin: 1.5", "[0, 0.99]"), ("first_lateral_min: 10 Hz", "first_lateral_min: 10 s", "dimension"),
        ("floors: 3", "floors: 9", "[1, 8]"), ("floors: 3", "floors: three", "number"),
        ("stowed_clearance: [221.5 mm, 371.5 mm]", "stowed_clearance: [221.5 mm]", "list of 2"),
        ("young_modulus: 70 GPa", "young_modulus: 70 kg", "dimension"),
        ("wall_areal_mass: 4.5 kg/m^2", "wall_areal_mass: -4.5", "must not be negative"),
        ("{name: PRO, volume: 749 L,", "{name: PRO, volume: 749 m,", "dimension"),
        ("{name: PRO, volume: 749 L, propellant_mass: 970 kg,", "{name: PRO, volume: 749 L,", "exactly one"),
        ("{name: PLR, subsystem: payload, shape: box,", "{name: PLR, subsystem: payload, shape: sphere,", "must be one of"),
        ("{name: PLR, subsystem: payload, shape: box,", "{name: PLR, subsystem: payload, colour: red, shape: box,", "unknown key"),
        ("{name: PWB, count: 2,", "{name: PWB, count: 0,", "[1, 1000]"),
        ("{name: ACSE, count: 2, subsystem: aocs, mount: wall,", "{name: ACSE, count: 2, subsystem: aocs, mount: ceiling,",
         "must be one of"),
        ("  stowed: {size:", "  folded: {size:", "unknown key"),
        ("expected_com_z: 1346 mm", "expected_com_z: 1346 deg", "dimension"),
        ("tanks:", "tanks: []\nold_tanks:", "unknown key"),
        ("{name: PLR, subsystem: payload,", "{name: PLT, subsystem: payload,", "duplicate unit name"),
        ("{name: PLR, subsystem: payload,", "{name: P LR, subsystem: payload,", "only letters")]:
    add("bus", re.sub(r"\W", "_", new)[:40], sub1(bus_file, old, new), 2, frag, BUS)

mission = sub1(sub1(example("geo-comsat.yaml"), "bus: layout/geo-comsat.yaml", "bus: ../../../examples/layout/geo-comsat.yaml"),
               "  - maneuvers/slew-5deg.yaml", "  - ../../../examples/maneuvers/slew-5deg.yaml")
MIS = "design FILE --out {tmp}/mission --quiet"
for old, new, frag in [
        ("seed: 1\n", "seed: -1\n", "[0, 2000000000]"), ("com_points: 4", "com_points: 50", "[2, 20]"),
        ("bus_runs: 4", "bus_runs: 0", "[1, 1000]"), ("bus_runs: 4", "bus_rounds: 4", "unknown key"),
        ("pointing_after_settling: 0.1 deg", "pointing_after_settling: 0.1 m", "dimension"),
        ("pointing_after_settling: 0.1 deg", "pointing_limit: 0.1 deg", "unknown key"),
        ("name: geo-comsat\n", "name: geo-comsat\ncolour: blue\n", "unknown key"),
        ("  - ../../../examples/maneuvers/slew-5deg.yaml", "  - 5", "no such file"),
        ("maneuvers:", "maneuvers: []\nold_maneuvers:", "unknown key"),
        ("  name: geo-comsat-12\n", "  name: geo-comsat-12\n  body: {size: [2, 2, 2], frame_origin: body_centre}\n",
         "comes from the bus")]:
    add("mission", re.sub(r"\W", "_", new)[:40], sub1(mission, old, new), 2, frag, MIS)

# ---------------------------------------------------------------- names are names (issue 39 item 7)
# (appended: earlier ids stay stable). Names become file and folder names.
for label, new, frag in [("slash", "name: a/b", "only letters"), ("dotdot", "name: ..", "only dots"),
                         ("space", "name: slew five", "only letters"), ("backslash", 'name: "a\\\\b"', "only letters")]:
    add("maneuver", "name-" + label, sub1(slew, "name: slew-5deg", new), 2, frag, SIM)
add("maneuver", "thruster-error-twice",
    sub1(slew, "settling_band: 0.1 deg", "settling_band: 0.1 deg\ndisturbances: {thruster_errors: "
         "[{name: T1, thrust_error: 0.1}, {name: T1, thrust_error: -0.1}]}"), 2, "a second error", SIM)
add("maneuver", "thruster-error-name-slash",
    sub1(slew, "settling_band: 0.1 deg", "settling_band: 0.1 deg\ndisturbances: {thruster_errors: [{name: T/1}]}"),
    2, "only letters", SIM)
for old, new, frag in [
        ("{name: PRO, volume: 749 L,", "{name: PRF, volume: 749 L,", "duplicate tank name"),
        ("{name: PRO, volume: 749 L,", "{name: ../PRO, volume: 749 L,", "only letters"),
        ("{name: PLR, subsystem: payload,", "{name: PLR/2, subsystem: payload,", "only letters"),
        ("{name: PLR, subsystem: payload,", "{name: " + "Q" * 65 + ", subsystem: payload,", "longer than 64"),
        ("{name: PWB, count: 2,", "{name: " + "W" * 64 + ", count: 2,", "of count 2"),
        ("{subsystem: payload, floor:", "{subsystem: paylod, floor:", "belongs to this subsystem"),
        ("capacity: 2600 kg", "capacity: 0x10", "not a number"),
        ("floors: 3", "floors: 0x3", "number")]:
    add("bus", "name-" + re.sub(r"\W", "_", new)[:36], sub1(bus_file, old, new), 2, frag, BUS)
for old, new, frag in [
        ("  - ../../../examples/maneuvers/slew-5deg.yaml", "  - {name: a/b, controller: none, sequence: [{type: coast, duration: 1 s}]}",
         "only letters"),
        ("  - ../../../examples/maneuvers/slew-5deg.yaml",
         "  - ../../../examples/maneuvers/slew-5deg.yaml\n  - ../../../examples/maneuvers/slew-5deg.yaml", "a second manoeuvre"),
        ("seed: 1\n", "seed: 0x1\n", "number")]:
    add("mission", "name-" + re.sub(r"\W", "_", new)[:36], sub1(mission, old, new), 2, frag, MIS)
add("parts", "description-map", sub1(parts, "description: GEO bus mass-properties example (illustrative values)", "description: {a: 1}"), 2, "single value (text)", MP)
add("parts", "mass-hex", sub1(parts, P_MASS, "mass: 0x10"), 2, "number", MP)

# checks up front, at the user's line (issue 39 item 6): appendages of a design file
APP = "plume_half_angle: 15 deg\nappendages:\n  - {name: A, center: [0, 3 m, 0], half_edge_u: [0, 1 m, 0], half_edge_v: [0, 0, 1 m]}\n"
for label, extra, frag in [
        ("appendage-twice", "  - {name: A, center: [0, -3 m, 0], half_edge_u: [0, 1 m, 0], half_edge_v: [0, 0, 1 m]}\n",
         "duplicate appendage name"),
        ("appendage-zero-edge", "  - {name: B, center: [0, -3 m, 0], half_edge_u: [0, 0, 0], half_edge_v: [0, 0, 1 m]}\n",
         "zero-length"),
        ("appendage-parallel", "  - {name: B, center: [0, -3 m, 0], half_edge_u: [0, 1 m, 0], half_edge_v: [0, 2 m, 0]}\n",
         "parallel")]:
    add("design", "upfront-" + label, sub1(design, "plume_half_angle: 15 deg\n", APP + extra), 2, frag, OPT_T)
passwd_like = b"root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n"
add("bus", "not-yaml-text", passwd_like, 2, "must be a map", BUS)
add("mission", "not-yaml-text", passwd_like, 2, "top level", MIS)

with open(os.path.join(HERE, "manifest.tsv"), "w") as f:
    f.write("# id\texit\tfragment\targuments\tnote  (generated by generate.py)\n")
    for c in cases:
        f.write("\t".join(str(x) for x in c) + "\n")
print(len(cases), "cases")
