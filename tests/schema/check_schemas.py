#!/usr/bin/env python3
"""Checks the JSON Schemas of schemas/ (generated from the readers' field
definitions: `satlayout schema KIND`) with python3-jsonschema:

1. every schema is a valid draft 2020-12 schema;
2. every example in examples/ names its schema on a
   `# yaml-language-server: $schema=...` line and validates against it
   (and tests/bad_inputs/result-base.json against layout-result);
3. every file of the bad-input corpus (tests/bad_inputs/manifest.tsv) gets
   the verdict tests/schema/bad_inputs.tsv gives it: `schema-fails` (the
   schema rejects it, as the reader does), `reader-only` (the reader rejects
   it for a rule the schema cannot state, the reason given), `not-data` (no
   YAML data for a schema: a syntax error, bytes or text the YAML subset
   refuses before any data exists) or `valid` (a file the reader accepts: the
   schema must accept it too); at least 50 must be `schema-fails`.

Usage: check_schemas.py SOURCE_DIR [--write]  (--write rewrites bad_inputs.tsv,
keeping the reasons already written). Registered in ctest (tests/schema)."""
import glob, json, os, re, sys

import jsonschema
import yaml

SRC = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
WRITE = "--write" in sys.argv
MANIFEST = os.path.join(SRC, "tests", "schema", "bad_inputs.tsv")
MODELINE = re.compile(r"^#\s+yaml-language-server:\s*\$schema=(\S+)", re.M)
passed, failed = 0, 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAILED:", what)


def validator(kind):
    with open(os.path.join(SRC, "schemas", kind + ".schema.json")) as f:
        schema = json.load(f)
    return jsonschema.Draft202012Validator(schema)


def errors(v, data):
    return [e.message for e in v.iter_errors(data)]


def load(path):
    with open(path, "rb") as f:
        return yaml.safe_load(f)


kinds = sorted(os.path.basename(p)[: -len(".schema.json")] for p in glob.glob(os.path.join(SRC, "schemas", "*.schema.json")))
validators = {}
for kind in kinds:
    with open(os.path.join(SRC, "schemas", kind + ".schema.json")) as f:
        schema = json.load(f)
    try:
        jsonschema.Draft202012Validator.check_schema(schema)
        check(True, kind)
    except jsonschema.SchemaError as e:
        check(False, f"schemas/{kind}.schema.json is not a valid 2020-12 schema: {e.message}")
    validators[kind] = jsonschema.Draft202012Validator(schema)
check(len(kinds) >= 8, f"schemas/ holds {len(kinds)} kinds, expected at least 8")

# 2. the examples
examples = sorted(glob.glob(os.path.join(SRC, "examples", "**", "*.yaml"), recursive=True))
check(len(examples) >= 15, f"{len(examples)} examples found")
for path in examples:
    rel = os.path.relpath(path, SRC)
    text = open(path, encoding="utf-8").read()
    m = MODELINE.search(text)
    if not m:
        check(False, f"{rel}: no '# yaml-language-server: $schema=' line")
        continue
    target = os.path.normpath(os.path.join(os.path.dirname(path), m.group(1)))
    kind = os.path.basename(target)[: -len(".schema.json")]
    if not os.path.isfile(target) or kind not in validators:
        check(False, f"{rel}: its $schema {m.group(1)} is not a file of schemas/")
        continue
    errs = errors(validators[kind], load(path))
    check(not errs, f"{rel} ({kind}): {errs[:3]}")
result_base = os.path.join(SRC, "tests", "bad_inputs", "result-base.json")
errs = errors(validators["layout-result"], load(result_base))
check(not errs, f"tests/bad_inputs/result-base.json (layout-result): {errs[:3]}")

# 3. the bad-input corpus
COMMANDS = [("massprops ", "parts"), ("thrusters analyze ", "thrusters"), ("thrusters allocate ", "thrusters"),
            ("layout optimize ", "layout"), ("layout check ", "layout-result"), ("thrusters optimize ", "thruster-design"),
            ("layout design ", "bus-design"), ("design ", "mission")]


def case_file(args):
    """(kind, path) of the case's input file under {dir}, or None."""
    words = args.split()
    files = [w for w in words if w.startswith("{dir}/") and (w.endswith(".yaml") or w.endswith(".json"))]
    if not files:
        return None
    if args.startswith("thrusters simulate "):
        return "maneuver", files[-1].replace("{dir}", os.path.join(SRC, "tests", "bad_inputs"))
    for prefix, kind in COMMANDS:
        if args.startswith(prefix):
            return kind, files[0].replace("{dir}", os.path.join(SRC, "tests", "bad_inputs"))
    return None


REASONS = [  # (fragment of the reader's message, why the schema cannot say it)
    ("duplicate key", "a duplicate key is lost when YAML becomes data (the last one wins)"),
    ("duplicate", "unique names across list items"),
    ("anchors", "the YAML subset: anchors, aliases, tags are text, resolved before any data exists"),
    ("alias", "the YAML subset: anchors, aliases, tags are text, resolved before any data exists"),
    ("tags", "the YAML subset: anchors, aliases, tags are text, resolved before any data exists"),
    ("NUL", "a NUL inside a quoted name is refused by the YAML subset's scan of the text"),
    ("not a number", ".nan and .inf load as JSON numbers; a NaN passes every bound"),
    ("not finite", "1e400 loads as inf; a pure number has no bound to fail"),
    ("must not exceed", "the physical bound of a quantity written with a unit (the pattern checks its form, not its size)"),
    ("dimension", "the dimension of a compound unit (the pattern checks single units only)"),
    ("outside", "a position against the body box (a rule across keys)"),
    ("triangle", "a physical inertia tensor (a rule across its components)"),
    ("semi-definite", "a physical inertia tensor (a rule across its components)"),
    ("symmetric", "a physical inertia tensor (a rule across its components)"),
    ("proper rotation", "an orthonormal matrix (a rule across its components)"),
    ("must not be zero", "a vector's length (a rule across its components)"),
    ("zero-length", "a vector's length (a rule across its components)"),
    ("parallel", "two vectors not parallel (a rule across keys)"),
    ("smaller than radius", "inner_radius below radius (a rule across keys)"),
    ("either", "which keys go together (a rule across keys)"),
    ("together", "which keys go together (a rule across keys)"),
    ("exactly one", "which keys go together (a rule across keys)"),
    ("needs `direction`", "which keys go together (a rule across keys)"),
    ("required key", "a key required unless another is given (a rule across keys)"),
    ("gives an Isp", "the Isp of thrust / mass flow (a rule across keys)"),
    ("two different", "a pair of two different components (a rule across keys)"),
    ("no component", "a name that must be another key's (a reference)"),
    ("no domain", "a name that must be another key's (a reference)"),
    ("no thruster", "a name that must be in another file (a reference)"),
    ("no such file", "a path that must name a file"),
    ("cannot open", "a path that must name a file"),
    ("regular file", "a path that must name a regular file"),
    ("folder", "a path that must name a regular file"),
    ("JSON object", "the content of another file"),
    ("penalty_start", "one setting against another (a rule across keys)"),
    ("at least one weight", "at least one of two weights positive (a rule across keys)"),
    ("even", "mirror pairs need an even count (a rule across keys)"),
    ("half the shortest", "a margin against the body's edges (a rule across keys)"),
    ("no two neighbours", "an Euler sequence's form (not stated as a pattern)"),
    ("without spaces", "a unit name without spaces (not stated as a pattern)"),
    ("slashes", "a face name without spaces or slashes (not stated as a pattern)"),
    ("whole number", "1e300 loads as a float: the schema's integer type takes whole floats of any size"),
    ("must lie in", "a bound the schema states on numbers; here the value is a string or a float it reads as whole"),
    ("recomputed", "a claim of the result file against the recomputation (layout check)"),
]


GENERIC = "a rule the schema does not state (see the reader's message)"


def verdict(kind, path, code, fragment):
    """(verdict, why) by running the schema."""
    try:
        data = load(path)
    except Exception as e:  # a syntax error, bytes, more than one document
        return "not-data", "PyYAML cannot load it: " + str(e).splitlines()[0][:60]
    errs = errors(validators[kind], data)
    if code == 0:
        return ("valid", "") if not errs else ("schema-stricter", "; ".join(errs)[:100])
    if errs:
        return "schema-fails", ""
    for frag, why in REASONS:
        if frag in fragment:
            return "reader-only", why
    return "reader-only", GENERIC


old = {}
if os.path.exists(MANIFEST):
    for line in open(MANIFEST, encoding="utf-8"):
        if line.startswith("#") or not line.strip():
            continue
        cols = line.rstrip("\n").split("\t")
        old[cols[0]] = cols
rows = []
for line in open(os.path.join(SRC, "tests", "bad_inputs", "manifest.tsv"), encoding="utf-8"):
    if line.startswith("#") or not line.strip():
        continue
    cid, code, fragment, args = line.rstrip("\n").split("\t")[:4]
    found = case_file(args)
    if not found:
        continue
    kind, path = found
    v, why = verdict(kind, path, int(code), fragment)
    if cid in old and old[cid][2] == v and len(old[cid]) > 3 and old[cid][3] and old[cid][3] != GENERIC:
        why = old[cid][3]  # keep a reason written by hand
    rows.append((cid, kind, v, why))
if WRITE:
    with open(MANIFEST, "w", encoding="utf-8") as f:
        f.write("# id\tkind\tverdict\twhy  (tests/schema/check_schemas.py --write; verdicts in its docstring)\n")
        for r in rows:
            f.write("\t".join(r) + "\n")
for cid, kind, v, why in rows:
    want = old.get(cid)
    check(want is not None and want[2] == v, f"{cid} ({kind}): the schema gives {v}, the manifest says "
          f"{want[2] if want else 'nothing'}")
    check(v != "schema-stricter", f"{cid} ({kind}): the reader accepts it, the schema does not: {why}")
    check(v != "reader-only" or bool(why), f"{cid}: reader-only without a reason")
fails = sum(1 for r in rows if r[2] == "schema-fails")
check(fails >= 50, f"{fails} bad inputs fail the schema, expected at least 50")
print(f"schema: {len(kinds)} kinds, {len(examples)} examples, {len(rows)} corpus files: {fails} schema-fails, "
      f"{sum(1 for r in rows if r[2] == 'reader-only')} reader-only, {sum(1 for r in rows if r[2] == 'not-data')} "
      f"not-data, {sum(1 for r in rows if r[2] == 'valid')} valid")
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
