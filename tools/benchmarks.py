#!/usr/bin/env python3
"""Measures satlayout's current figures and writes docs/benchmarks.md.

usage: tools/benchmarks.py [--build DIR] [--only S,...] [--skip S,...]
                           [--render-only] [--page FILE]

Runs the Google Benchmark programs of BUILD/bench and a few end-to-end
commands of BUILD/apps/satlayout/satlayout, keeps each section's raw result
in BUILD/benchmarks/SECTION.json (with the date, commit and load average it
was measured at) and renders the page from every section found there, so one
section can be measured again alone (--only) and the rest of the page stays
(a section with no stored result keeps its text from the page as it is).
A section never measured is rendered as a marked gap naming the command that
fills it. Sections: {sections}.

Run it niced on a shared machine (nice -n 10 tools/benchmarks.py); processor
times are then the figures to compare, wall times only bound them.
"""
import argparse
import datetime
import json
import os
import platform
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# ---------------------------------------------------------------- running

def run(cmd, check=True):
    """(wall s, processor s of the child, exit code, stdout) of one command."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if check and p.returncode != 0:
        sys.exit(f"benchmarks: {' '.join(cmd)} exited {p.returncode}:\n{p.stderr[-2000:]}")
    return wall, cpu, p.returncode, p.stdout


def gbench(build, program, extra=()):
    """Median (over repetitions) of each Google Benchmark of a program, by run name."""
    cmd = [os.path.join(build, "bench", program), "--benchmark_format=json", *extra]
    _, _, _, out = run(cmd)
    rows = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        rows[b.get("run_name", b["name"])] = b
    return {"command": " ".join(["build/bench/" + program, *extra]), "rows": rows}


def by_name(rows):
    """The rows keyed by benchmark and arguments only ("BM_X/20/0", without "/iterations:1", "/real_time")."""
    strip = lambda k: "/".join(p for p in k.split("/") if not p.startswith(("iterations:", "real_time", "manual_time")))
    return {strip(k): v for k, v in rows.items()}


def load():
    return round(os.getloadavg()[0], 1)


def commit():
    sha = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    # Changes to what is built and measured (not to the documents or this script).
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", "src", "apps", "bench",
                            "tools/layout_family", "examples", "cmake", "CMakeLists.txt"], cwd=ROOT,
                           capture_output=True, text=True).stdout.strip()
    return sha + (" + local changes" if dirty else "")


def median(values):
    return statistics.median(values) if values else float("nan")


def read_json(path):
    with open(path) as f:
        return json.load(f)


# ---------------------------------------------------------------- sections: measure

REPS = ["--benchmark_repetitions=3", "--benchmark_report_aggregates_only=true"]


def measure_allocation(build, exe, tmp):
    return gbench(build, "bench_allocation", ["--benchmark_min_time=0.3", *REPS])


def measure_capability(build, exe, tmp):
    return gbench(build, "bench_capability", REPS)


def measure_mass(build, exe, tmp):
    return gbench(build, "bench_mass_properties", REPS)


def measure_layout_eval(build, exe, tmp):
    return gbench(build, "bench_layout", [])


def measure_thruster_design(build, exe, tmp):
    bench = gbench(build, "bench_thruster_design", [])
    cmd = [exe, "thrusters", "study", "examples/thrusters/study-t.yaml", "--counts", "4,6,8,12", "--algorithms",
           "de,ga", "--runs", "10", "--threads", "2", "--quiet", "--out", os.path.join(tmp, "study")]
    wall, cpu, _, _ = run(cmd)
    return {"bench": bench, "study": {"command": " ".join(cmd[1:-1]) + " DIR", "wall": wall, "cpu": cpu}}


def measure_attitude(build, exe, tmp):
    bench = gbench(build, "bench_attitude", ["--benchmark_filter=Hold24h"])
    hold = [exe, "thrusters", "simulate", "examples/thrusters/reference-6.yaml", "examples/maneuvers/hold-24h.yaml",
            "--quiet", "--out", os.path.join(tmp, "hold")]
    wall, cpu, _, _ = run(hold)
    timing = read_json(os.path.join(tmp, "hold", "timing.json"))["runs"][0]
    mc = [exe, "thrusters", "simulate", "examples/thrusters/reference-6.yaml", "examples/maneuvers/hold-1h.yaml",
          "--quiet", "--monte-carlo", "1000", "--seed", "1", "--threads", "2", "--out", os.path.join(tmp, "mc")]
    mc_wall, mc_cpu, _, _ = run(mc)
    outcome = read_json(os.path.join(tmp, "mc", "monte_carlo.json"))
    return {"bench": bench,
            "hold": {"command": " ".join(hold[1:-1]) + " DIR", "wall": wall, "cpu": cpu, "timing": timing},
            "monte_carlo": {"command": " ".join(mc[1:-1]) + " DIR", "wall": mc_wall, "cpu": mc_cpu,
                            "outcome": {k: outcome.get(k) for k in ("cases_run", "fuel", "pulses", "max_error")}}}


def measure_teng(build, exe, tmp):
    cases = {}
    for case in ("teng-2010", "teng-2010-r600"):
        out = os.path.join(tmp, case)
        cmd = [exe, "layout", "optimize", f"examples/layout/{case}.yaml", "--seed", "1", "--runs", "10",
               "--threads", "1", "--quiet", "--out", out]
        wall, cpu, _, _ = run(cmd)
        _, _, check, _ = run([exe, "layout", "check", "--quiet", os.path.join(out, "result.json")], check=False)
        result, timing = read_json(os.path.join(out, "result.json")), read_json(os.path.join(out, "timing.json"))
        cases[case] = {"command": " ".join(cmd[1:-1]) + " DIR", "wall": wall, "cpu": cpu, "check_exit": check,
                       "statistics": result["statistics"], "runs": [r["objective"] for r in result["runs"]],
                       "stops": [r["stop"] for r in result["runs"]],
                       "run_cpu": [r["cpu_seconds"] for r in timing["runs"]],
                       "run_wall": [r["seconds"] for r in timing["runs"]]}
    return cases


def bus_seed(exe, seed, out):
    """One `layout design` seed, checked by `layout check` and the independent Python check."""
    cmd = [exe, "layout", "design", "examples/layout/geo-comsat.yaml", "--seed", str(seed), "--runs", "1", "--quiet",
           "--out", out]
    wall, cpu, code, _ = run(cmd, check=False)
    result_file = os.path.join(out, "result.json")
    _, _, check, _ = run([exe, "layout", "check", "--quiet", result_file], check=False)
    _, _, indep, _ = run([sys.executable, "bench/check_layout_result.py", result_file], check=False)
    r, t = read_json(result_file), read_json(os.path.join(out, "timing.json"))
    d = r["design"]
    p = d["conditions"]["nominal"]["mass_properties"]["products"]
    return {"seed": seed, "exit": code, "feasible": r["feasible"], "check_exit": check, "independent_exit": indep,
            "wall": wall, "cpu": cpu, "detail_cpu": sum(x["cpu_seconds"] for x in t["detail_runs"]),
            "products": abs(p["Ixy"]) + abs(p["Iyz"]) + abs(p["Ixz"]), "attempts": len(d["attempts"]),
            "design": d, "components": {c["name"]: c["position"] for c in r["components"]},
            "constraints": [c for c in r["constraints"] if c["name"].startswith(("near", "far"))]}


def measure_bus(build, exe, tmp, seeds=10):
    rows = [bus_seed(exe, s, os.path.join(tmp, f"seed-{s}")) for s in range(1, seeds + 1)]
    for row in rows[1:]:  # the full design only of seed 1
        del row["design"], row["components"], row["constraints"]
    return {"command": "layout design examples/layout/geo-comsat.yaml --seed N --runs 1 --quiet --out DIR",
            "seeds": rows}


def measure_design(build, exe, tmp):
    out = os.path.join(tmp, "design")
    cmd = [exe, "design", "examples/geo-comsat.yaml", "--quiet", "--out", out]
    wall, cpu, code, _ = run(cmd, check=False)
    d = read_json(os.path.join(out, "design.json"))
    timing = read_json(os.path.join(out, "timing.json"))
    again_wall, again_cpu, again_code, _ = run(cmd, check=False)  # every stage reused
    return {"command": "design examples/geo-comsat.yaml --quiet --out DIR", "wall": wall, "cpu": cpu, "exit": code,
            "again": {"wall": again_wall, "cpu": again_cpu, "exit": again_code},
            "requirements": len(d.get("requirements", [])), "failed": d.get("failed_requirements"), "timing": timing}


def measure_thermal_harness(build, exe, tmp):
    terms = gbench(build, "bench_thermal_harness", REPS)
    layout = gbench(build, "bench_layout", ["--benchmark_filter=BM_FamilyEvaluation(Dense|Random)/1/40$", *REPS])
    return {"terms": terms, "layout": layout}


def measure_suite(build, exe, tmp):
    cmd = ["ctest", "--test-dir", build, "-j2", "--timeout", "600"]
    wall, cpu, code, out = run(cmd, check=False)
    summary = next((line for line in out.splitlines() if "tests passed" in line), "")
    return {"command": "ctest --test-dir build -j2 --timeout 600", "wall": wall, "cpu": cpu, "exit": code,
            "summary": summary.strip()}


# ---------------------------------------------------------------- sections: render

def rate(v):
    return f"{v / 1e6:.2f} M/s" if v >= 1e6 else f"{v / 1e3:.1f} k/s" if v >= 1e3 else f"{v:.0f} /s"


def duration(seconds):
    if seconds >= 1:
        return f"{seconds:.2f} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.2f} ms"
    return f"{seconds * 1e6:.2f} µs"


def cpu_seconds(row):
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[row.get("time_unit", "ns")]
    return row["cpu_time"] * unit, row["real_time"] * unit


def table(head, rows):
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def render_allocation(r):
    rows = by_name(r["rows"])
    methods = [("pinv, mixed", "BM_Pinv_Mixed"), ("redistributed, mixed", "BM_Redistributed_Mixed"),
               ("redistributed, inside", "BM_Redistributed_Inside"), ("lp fast path, mixed", "BM_LpFast_Mixed"),
               ("lp fast path, inside", "BM_LpFast_Inside"), ("lp via Clp, mixed", "BM_LpClp_Mixed")]
    body = [[label] + [rate(rows[f"{name}/{n}"]["items_per_second"]) for n in (6, 12, 16)] for label, name in methods]
    red, lp = rows["BM_Redistributed_Mixed/12"]["items_per_second"], rows["BM_LpFast_Mixed/12"]["items_per_second"]
    verdict = lambda ok: "met" if ok else "**not met**"
    return (f"Allocations per second of processor time (median of 3), 4096 demands cycled. n = 6: "
            f"`reference-6.yaml`, 12: `geo-12.yaml`, 16: a random layout on the 2 m cube. Mixed: random directions "
            f"up to a third of Σ F_max |a_i| (about half outside the attainable set); inside: a third of that.\n\n"
            + table(["method", "n = 6", "n = 12", "n = 16"], body)
            + f"\n\nTargets at n = 12: redistributed ≥ 1 M/s ({verdict(red >= 1e6)}: {rate(red)}), "
              f"lp ≥ 100 k/s ({verdict(lp >= 1e5)}: {rate(lp)}).")


def render_capability(r):
    rows = by_name(r["rows"])
    funcs = [("`positively_spans`", "BM_PositivelySpans"), ("`capability_radius`", "BM_CapabilityRadius"),
             ("`ams_volume` (zonotope formula)", "BM_AmsVolume"), ("`max_torque_along` (one direction)", "BM_MaxTorqueAlong")]
    body = [[label] + [duration(cpu_seconds(rows[f"{name}/{n}"])[0]) for n in (6, 12, 16)] for label, name in funcs]
    return ("Processor time per call (median of 3), a random positively spanning torque matrix "
            "(arms up to 1.5 m, 10 N, seed 2026).\n\n" + table(["function", "n = 6", "n = 12", "n = 16"], body))


def render_mass(r):
    rows = by_name(r["rows"])
    body = [[n, duration(cpu_seconds(rows[f"BM_MassProperties/{n}"])[0]),
             rate(rows[f"BM_MassProperties/{n}"]["items_per_second"]).replace("/s", " parts/s")] for n in (20, 200)]
    return ("Mass properties of n random boxes (the inner loop of every layout objective), processor time "
            "(median of 3).\n\n" + table(["parts", "per call", "rate"], body))


def render_layout_eval(r):
    rows = by_name(r["rows"])
    ev = [[n, f"{cpu_seconds(rows[f'BM_LayoutEvaluation/{n}'])[0] * 1e6:.1f}",
           f"{rows[f'BM_LayoutEvaluation/{n}']['candidate_pairs']:.0f}"] for n in (20, 50, 100, 200)]
    fam = []
    for shape, label in ((0, "round plate"), (1, "deck")):
        for n in (10, 40, 160, 320):
            dense, rnd = rows[f"BM_FamilyEvaluationDense/{shape}/{n}"], rows[f"BM_FamilyEvaluationRandom/{shape}/{n}"]
            fam.append([label, n, f"{cpu_seconds(dense)[0] * 1e6:.1f}", f"{cpu_seconds(rnd)[0] * 1e6:.1f}"])
    ttf = []
    for n in (20, 50, 100, 200):
        a, b = rows[f"BM_LayoutTimeToFeasible/{n}/0"], rows[f"BM_LayoutTimeToFeasible/{n}/100"]
        ok = lambda x: "yes" if x["feasible"] else "**no**"
        ttf.append([n, f"{cpu_seconds(a)[0]:.3f}", ok(a), f"{a['f']:.1e}", f"{cpu_seconds(b)[0]:.3f}",
                    f"{b['steps']:.0f}", ok(b), f"{b['f']:.1e}"])
    return ("One evaluation of the smooth objective with its gradient, processor time: n random boxes and cylinders "
            "covering 35 % of a deck (random start, many overlaps), and instances of the layout family "
            "(`tools/layout_family`, fill 0.65) at their known packing (dense) and at a random start.\n\n"
            + table(["n", "cpu [µs]", "candidate pairs"], ev) + "\n\n"
            + table(["family", "N", "dense [µs]", "random start [µs]"], fam) + "\n\n"
            "Time to an exactly feasible layout, one run of the random deck problem: the local solve and the "
            "penalty polish alone (0 annealing steps), and with at most 100 steps (patience 50).\n\n"
            + table(["n", "local only: cpu [s]", "feasible", "f [kg·m²]", "SA: cpu [s]", "steps", "feasible",
                     "f [kg·m²]"], ttf))


def render_thruster_design(r):
    rows = by_name(r["bench"]["rows"])
    body = [[name.replace("BM_", ""), b.get("label", ""), duration(cpu_seconds(b)[0]), duration(cpu_seconds(b)[1])]
            for name, b in rows.items()]
    s = r["study"]
    return ("Google Benchmark `bench_thruster_design` (processor and wall time per iteration; every figure of merit on "
            "the fired pulses, under the shipped `reallocate` and under `drop`):\n\n"
            + table(["benchmark", "algorithm, minimum-on-time policy", "cpu", "wall"], body)
            + f"\n\n`satlayout {s['command']}` (80 runs, 2 threads): {s['wall']:.1f} s wall, {s['cpu']:.1f} s "
              f"processor (target: under 2 minutes).")


def render_attitude(r):
    body = []
    for name, b in by_name(r["bench"]["rows"]).items():
        cpu, wall = cpu_seconds(b)
        body.append([name.split("/")[1].replace("reference6", "reference-6").replace("geo12", "geo-12"),
                     duration(wall), duration(cpu), f"{86400 / cpu:,.0f}×"])
    h, mc = r["hold"], r["monte_carlo"]
    o = mc["outcome"]
    deg = 180 / 3.141592653589793
    return ("The 24 h GEO hold (`examples/maneuvers/hold-24h.yaml`: t_s = 0.2 s, gravity gradient and SRP, "
            "redistributed allocation, 432 000 control periods), median of 3 in the program:\n\n"
            + table(["configuration", "wall per 24 h", "cpu per 24 h", "real time per cpu"], body)
            + f"\n\nThrough the CLI with reading and writing every file (`satlayout {h['command']}`): "
              f"{h['wall']:.2f} s wall, {h['cpu']:.2f} s processor, {h['timing'].get('real_time_factor', 0):,.0f}× "
              f"real time in wall time (timing.json). Target: ≥ 50 000× real time on one core (the day in under "
              f"2 s): {'met' if 86400 / h['cpu'] >= 5e4 else '**not met**'} in processor time.\n\n"
              f"Monte Carlo of {o['cases_run']} one-hour holds on 2 threads (`satlayout {mc['command']}`): "
              f"{mc['wall']:.1f} s wall, {mc['cpu']:.1f} s processor; fuel per hour p50 "
              f"{o['fuel']['p50'] * 1e3:.3f} g, p99 {o['fuel']['p99'] * 1e3:.3f} g; pulses p50 {o['pulses']['p50']:.0f}; "
              f"largest pointing error p99 {o['max_error']['p99'] * deg:.3f}°.")


def render_teng(r):
    body = []
    for case, c in r.items():
        st = c["statistics"]
        at_best = sum(1 for f in c["runs"] if f <= st["best_objective"] * (1 + 1e-6))
        body.append([case, f"{st['feasible_runs']}/{st['runs']}", f"{st['best_objective']:.3f}",
                     f"{at_best}/{len(c['runs'])}", f"{st['median_objective']:.3f}", f"{median(c['run_cpu']):.2f}",
                     f"{median(c['run_wall']):.2f}", "ok" if c["check_exit"] == 0 else "**failed**"])
    cmd = next(iter(r.values()))["command"].replace("teng-2010.yaml", "CASE.yaml")
    return (f"`satlayout {cmd}`, then `satlayout layout check` of the result (10 seeds, one thread). The best "
            f"f = 111.701 kg·m² is the perfect packing of SPEC §3.4; a run ending above it is feasible but stuck.\n\n"
            + table(["case", "exactly feasible", "best f [kg·m²]", "runs at the best f", "median f [kg·m²]",
                     "median cpu a run [s]", "median wall a run [s]", "`layout check`"], body))


def bus_seed_table(seeds):
    ok = lambda code: "ok" if code == 0 else "**failed**"
    body = [[s["seed"], "yes" if s["feasible"] else "**no**", ok(s["check_exit"]), ok(s["independent_exit"]),
             f"{s['wall']:.2f}", f"{s['detail_cpu']:.2f}", f"{s['products']:.1e}"] for s in seeds]
    return table(["seed", "exactly feasible", "`layout check`", "independent check", "wall [s]",
                  "detail-layout cpu [s]", "nominal Σ\\|products\\| [kg·m²]"], body)


def bus_seed1_table(s):
    d = s["design"]
    conf, k = d["configuration"], d["conditions"]
    mm = lambda v: f"{v * 1e3:.1f}"
    size = " × ".join(f"{v * 1e3:.0f}" for v in conf["bus_size"])
    floors = " / ".join(f"{f['plate_z'] * 1e3:.0f}" for f in conf["floors"])
    rows = [["bus [mm]", size], ["floors at [mm]", floors],
            ["wet mass, margin", f"{d['mass_budget']['wet']:.1f} kg, {d['mass_budget']['margin'] * 100:.1f} %"],
            ["first lateral / axial mode", f"{d['modal_estimate']['lateral']['frequency']:.1f} / "
                                           f"{d['modal_estimate']['axial']['frequency']:.1f} Hz"]]
    for cond in ("nominal", "launch"):
        mp = k[cond]["mass_properties"]
        moments = ", ".join(f"{mp['inertia'][i][i]:.1f}" for i in range(3)) if "inertia" in mp else "-"
        rows.append([f"{cond}: Ix, Iy, Iz [kg·m²]", moments])
        rows.append([f"{cond}: CoM [mm]", ", ".join(mm(v) for v in mp["com"])])
    rows.append(["CoM migration nominal − launch along Z [mm]", mm(k["com_migration"][2])])
    for c in s["constraints"]:
        rows.append([f"{c['name']} ({'≤' if c['sense'] == '<=' else '≥'} {c['limit'] * 1e3:.1f} mm)",
                     f"{c['value'] * 1e3:.1f}"])
    return table(["seed 1", "value"], rows)


def render_bus(r):
    seeds = r["seeds"]
    feasible = sum(1 for s in seeds if s["feasible"])
    balanced = sum(1 for s in seeds if s["products"] <= 1e-3)
    return (f"Study L's satellite end to end, `satlayout {r['command']}` for seeds 1–{len(seeds)}; each result "
            f"re-checked by `layout check` and by `bench/check_layout_result.py`, an independent Python check of "
            f"overlaps (separating axes), containment, keep-outs, the CoM box and the near/far distances.\n\n"
            + bus_seed_table(seeds)
            + f"\n\n{feasible}/{len(seeds)} exactly feasible; nominal Σ|products| ≤ 1e-3 kg·m² (the target) on "
              f"{balanced}/{len(seeds)} seeds{'' if balanced == len(seeds) else ' (**not met** on the others)'}; "
              f"median wall {median([s['wall'] for s in seeds]):.2f} s "
              f"a seed (target ≤ 60 s), median detail-layout processor time "
              f"{median([s['detail_cpu'] for s in seeds]):.2f} s. The design of seed 1 (the published values of "
              f"study L stand beside these in its `summary.md`):\n\n" + bus_seed1_table(seeds[0]))


def render_design(r):
    t = r["timing"]
    stages = t.get("stages", {})
    body = [[name, f"{s.get('wall_seconds', float('nan')):.2f}"] for name, s in stages.items()]
    failed = r["failed"] if isinstance(r["failed"], int) else len(r["failed"] or [])
    return (f"`satlayout {r['command']}` (the README's main job: bus, CoM path, 12 thrusters about every CoM, "
            f"capability, closed-loop slews): exit {r['exit']}, {failed} of {r['requirements']} requirements "
            f"failed; {r['wall']:.1f} s wall, {r['cpu']:.1f} s processor (budget: 3 minutes on 2 cores). Stage wall "
            f"times from `timing.json`:\n\n" + table(["stage", "wall [s]"], body)
            + f"\n\nA second run into the same folder reuses every stage: {r['again']['wall']:.2f} s wall.")


def render_thermal_harness(r):
    rows = by_name(r["terms"]["rows"])
    us = lambda name: cpu_seconds(rows[name])[0] * 1e6
    flux = [[f"{step} mm", "free" if turned else "0°/90°", f"{rows[f'BM_SmoothFluxPenalty40/{step}/{turned}']['samples_per_panel']:.0f}",
             f"{us(f'BM_SmoothFluxPenalty40/{step}/{turned}'):.1f}"] for step in (20, 40) for turned in (0, 1)]
    once = [["exact flux maximum, 20 units on a panel, 0°/90°", duration(us("BM_ExactFluxMaximum20/0") * 1e-6)],
            ["exact flux maximum, 20 units, free rotations", duration(us("BM_ExactFluxMaximum20/1") * 1e-6)],
            ["harness: plan 60 connections (shortest sequence of portals)", duration(us("BM_HarnessPlan40") * 1e-6)],
            ["thermal check, 40 units, 49 nodes, 2 cases", duration(us("BM_ThermalCheck40") * 1e-6)]]
    harness = [["exact (a.e. gradient)", f"{us('BM_HarnessMass40/0'):.1f}"],
               ["smooth, δ = 10 mm", f"{us('BM_HarnessMass40/10'):.1f}"]]
    lay = by_name(r["layout"]["rows"])
    added = us("BM_SmoothFluxPenalty40/20/1") + us("BM_HarnessMass40/10")
    ratio = []
    for start, name in (("dense", "BM_FamilyEvaluationDense/1/40"), ("random start", "BM_FamilyEvaluationRandom/1/40")):
        base = cpu_seconds(lay[name])[0] * 1e6
        ratio.append([start, f"{base:.1f}", f"{added:.1f}", f"{(base + added) / base:.1f}×",
                      "met" if (base + added) / base <= 1.5 else "**not met**"])
    return ("`bench/bench_thermal_harness.cpp`, processor time per call (median of 3). The terms a layout "
            "optimiser evaluates at every step, 40 units: the smooth flux-density penalty with its gradient on two "
            "2.0 m × 3.0 m radiator panels of 20 units each (edge width twice the grid step; docs/thermal.md), "
            "and the harness mass with its gradient, 60 connections between 40 units on four walls and two floors "
            "(docs/harness.md).\n\n"
            + table(["grid step", "rotations", "samples per panel", "flux penalty, 2 panels [µs]"], flux) + "\n\n"
            + table(["harness mass term, 60 connections", "cpu [µs]"], harness) + "\n\n"
            "Against one evaluation of today's layout objective at N = 40 (the deck of the layout family, "
            "`bench_layout`), with the flux penalty at a 20 mm grid and free rotations plus the smooth harness term "
            "(target: within 1.5×):\n\n"
            + table(["layout at N = 40", "layout [µs]", "+ heat and harness [µs]", "ratio", "1.5× target"], ratio)
            + "\n\nThe grid penalty costs per sample under each unit's support and the smooth harness term per "
              "coordinate-descent sweep: both are far above a layout evaluation that touches only candidate pairs "
              "(docs/thermal.md, \"Cost\").\n\n"
            "What a verifier runs once per result:\n\n" + table(["check", "cpu"], once))


def render_suite(r):
    return (f"`{r['command']}`: {r['summary'] or 'exit ' + str(r['exit'])}, {r['wall'] / 60:.1f} min wall "
            f"(limit: 15 minutes on 2 cores).")


SECTIONS = {  # name: (title, measure, render), in the page's order
    "design": ("The main job", measure_design, render_design),
    "bus": ("Bus design, study L's satellite", measure_bus, render_bus),
    "teng": ("Layout: Teng et al. 2010", measure_teng, render_teng),
    "layout_eval": ("Layout: one evaluation, time to feasible", measure_layout_eval, render_layout_eval),
    "thruster_design": ("Thruster configuration design", measure_thruster_design, render_thruster_design),
    "attitude": ("Closed-loop attitude simulation", measure_attitude, render_attitude),
    "allocation": ("Control allocation", measure_allocation, render_allocation),
    "capability": ("Thruster capability", measure_capability, render_capability),
    "mass": ("Mass properties", measure_mass, render_mass),
    "thermal_harness": ("Heat and harness terms", measure_thermal_harness, render_thermal_harness),
    "suite": ("The test suite", measure_suite, render_suite),
}
# Filled from elsewhere, or re-measured on purpose only: rendered as a marked gap until measured.
PENDING = {}


# ---------------------------------------------------------------- the page

def build_type(build):
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            return next(line.split("=", 1)[1].strip() for line in f if line.startswith("CMAKE_BUILD_TYPE:"))
    except (OSError, StopIteration):
        return "unknown"


def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    with open("/proc/meminfo") as f:
        mem_kib = int(next(line.split()[1] for line in f if line.startswith("MemTotal")))
    cxx = subprocess.run(["c++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    debian = open("/etc/debian_version").read().strip() if os.path.exists("/etc/debian_version") else platform.platform()
    return f"{model}, {os.cpu_count()} cores, {mem_kib / 2**20:.0f} GiB; Debian {debian}; {cxx}"


def header(results, build):
    dates = sorted(r["measured"] for r in results.values())
    loads = [x for r in results.values() for x in (r["load_before"], r["load_after"])]
    span = f"{dates[0]} to {dates[-1]}" if dates else "never"
    return f"""# Benchmarks

Current figures only, each with the command that reproduces it. The page is
written by `tools/benchmarks.py` (run from the repository root after
`./scripts/build.sh`: `nice -n 10 tools/benchmarks.py`, or `--only SECTION`
to measure one section again); edit the script, not the page. The tuning
history of the layout optimiser (issue 13 and before, 3,600 lines) is in git:
`git show bc5db7d:docs/benchmarks.md`; the sections other documents cite by
title ("Layout: …", "The decks …") are sections of that version.

**Machine**: {machine()}. CMake build type {build_type(build)} (`./scripts/build.sh`).
Measured {span} (UTC) on a **shared 2-core machine**: other sessions were
building and testing at the same time (load average {min(loads, default=0):.1f}–{max(loads, default=0):.1f}
on 2 cores during the runs), so wall times are inflated, often several-fold;
processor time is what one core delivers and is the figure to compare.
Each section names the commit it was measured at. (Google Benchmark's banner
"Library was built as DEBUG" is about Debian's libbenchmark, not satlayout.)
"""


FOOTER = re.compile(r"^\*(\d{4}-\d\d-\d\d \d\d:\d\d) UTC, commit .*, load average ([\d.]+)–([\d.]+)\.\*$", re.M)


def page_sections(path):
    """The measured sections of the page now written, by title (a section never measured, or a page that does
    not exist yet, gives none): what a section without a stored result keeps, so that measuring one section in
    another build directory leaves the others as they were measured."""
    if not os.path.exists(path):
        return {}
    sections, title = {}, None
    for line in open(path, encoding="utf-8").read().split("\n"):
        if line.startswith("## "):
            title = line[3:].strip()
            sections[title] = []
        elif title is not None:
            sections[title].append(line)
    kept = {}
    for t, lines in sections.items():
        body = "\n".join(lines).strip("\n")
        m = FOOTER.search(body)
        if m and not body.startswith("**To be filled**"):
            kept[t] = (body + "\n", {"measured": m.group(1), "load_before": float(m.group(2)),
                                      "load_after": float(m.group(3))})
    return kept


def render_page(results, build, kept=None):
    kept = kept or {}
    stamps = dict(results)
    for name, (title, _, _) in SECTIONS.items():
        if name not in results and title in kept:
            stamps[name] = kept[title][1]
    parts = [header(stamps, build)]
    for name, (title, _, render) in SECTIONS.items():
        parts.append(f"## {title}\n")
        r = results.get(name)
        if r is None and title in kept:
            parts.append(kept[title][0])
            continue
        if r is None:
            why = PENDING.get(name, "not measured yet")
            parts.append(f"**To be filled**: {why}. `nice -n 10 tools/benchmarks.py --only {name}` measures it and "
                         f"writes it here.\n")
            continue
        parts.append(render(r["data"]) + "\n")
        parts.append(f"*{r['measured']} UTC, commit {r['commit']}, load average {r['load_before']}–{r['load_after']}.*\n")
    return "\n".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--only", default="", help="comma-separated sections to measure (default: all)")
    ap.add_argument("--skip", default="", help="comma-separated sections not to measure")
    ap.add_argument("--render-only", action="store_true", help="write the page from the stored results")
    ap.add_argument("--page", default=os.path.join(ROOT, "docs", "benchmarks.md"))
    args = ap.parse_args()
    build = os.path.abspath(args.build)
    exe = os.path.join(build, "apps", "satlayout", "satlayout")
    store = os.path.join(build, "benchmarks")
    os.makedirs(store, exist_ok=True)
    wanted = [s for s in (args.only.split(",") if args.only else SECTIONS) if s and s not in args.skip.split(",")]
    for s in wanted:
        if s not in SECTIONS:
            sys.exit(f"benchmarks: no section '{s}' (sections: {', '.join(SECTIONS)})")
    failed = []
    for s in [] if args.render_only else wanted:
        print(f"benchmarks: {s} ...", file=sys.stderr, flush=True)
        before = load()
        try:
            with tempfile.TemporaryDirectory(prefix=f"satlayout-bench-{s}-") as tmp:
                data = SECTIONS[s][1](build, exe, tmp)
        except (OSError, KeyError, ValueError, SystemExit) as e:  # the other sections still run
            print(f"benchmarks: {s} failed: {e}", file=sys.stderr)
            failed.append(s)
            continue
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M")
        record = {"measured": stamp, "commit": commit(), "load_before": before, "load_after": load(), "data": data}
        with open(os.path.join(store, s + ".json"), "w") as f:
            json.dump(record, f, indent=1)
    results = {}
    for s in SECTIONS:
        path = os.path.join(store, s + ".json")
        if os.path.exists(path):
            results[s] = read_json(path)
    page = render_page(results, build, page_sections(args.page))  # whole, or the old page stays
    with open(args.page + ".tmp", "w") as f:
        f.write(page)
    os.replace(args.page + ".tmp", args.page)
    print(f"benchmarks: wrote {args.page}", file=sys.stderr)
    if failed:
        sys.exit(f"benchmarks: not measured: {', '.join(failed)}")


if __name__ == "__main__":
    __doc__ = __doc__.format(sections=", ".join(SECTIONS))
    main()
