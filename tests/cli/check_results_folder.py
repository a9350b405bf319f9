#!/usr/bin/env python3
"""Checks a results folder's provenance independently of the program:
every provenance.json field is present and non-empty, each input copied
into inputs/ hashes (hashlib) to the recorded SHA-256 and equals its source,
for a study, summary.json agrees with runs.json, and for a benchmark
campaign every run record (runs.json, runs.csv, runs/*.json) names the
program version, commit and kernel of provenance.json and the SHA-256 of
its problem's copied definition, with the solver's options.
    check_results_folder.py FOLDER ROLE...   (the input roles expected, in order)"""
import hashlib
import json
import os
import sys


def fail(what):
    print("FAIL: " + what)
    sys.exit(1)


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def number(v):
    return float(v)  # also "inf", "nan" (how the records write them)


folder, roles = sys.argv[1], sys.argv[2:]
p = json.load(open(os.path.join(folder, "provenance.json")))
for key in ["program", "version", "commit", "build_type", "compiler", "sample_kernel", "date_utc", "host", "command_line"]:
    if not isinstance(p.get(key), str) or not p[key]:
        fail("provenance.json: '%s' missing or empty" % key)
if p["sample_kernel"] not in ("avx2", "baseline"):
    fail("provenance.json: sample_kernel is '%s'" % p["sample_kernel"])
for lib in ["Ipopt", "NLopt", "Ceres", "Eigen", "yaml-cpp"]:
    if not p.get("libraries", {}).get(lib):
        fail("provenance.json: no %s version" % lib)
if not p.get("options"):
    fail("provenance.json: no options")
if [i["role"] for i in p["inputs"]] != roles:
    fail("inputs %s, expected roles %s" % ([i["role"] for i in p["inputs"]], roles))
for i in p["inputs"]:
    copy = os.path.join(folder, i["copy"])
    if not i["copy"].startswith("inputs/") or sha256(copy) != i["sha256"]:
        fail("%s: SHA-256 %s, recorded %s" % (copy, sha256(copy), i["sha256"]))
    if sha256(i["source"]) != i["sha256"]:
        fail("%s: differs from its copy %s" % (i["source"], copy))
    if os.path.getsize(copy) != i["bytes"]:
        fail("%s: size differs from the recorded %d bytes" % (copy, i["bytes"]))

runs_file = os.path.join(folder, "runs.json")
bench = os.path.exists(os.path.join(folder, "campaign.json")) or (
    os.path.exists(runs_file) and isinstance(json.load(open(runs_file)), list))
if bench:
    import csv
    problems = {i["sha256"] for i in p["inputs"] if i["role"] == "problem"}
    records = json.load(open(runs_file))
    single = [json.load(open(os.path.join(folder, "runs", f))) for f in sorted(os.listdir(os.path.join(folder, "runs")))]
    rows = list(csv.DictReader(open(os.path.join(folder, "runs.csv"))))
    if not records or len(rows) != len(records):
        fail("runs.json has %d records, runs.csv %d rows" % (len(records), len(rows)))
    for where, r in [("runs.json", r) for r in records] + [("runs/", r) for r in single] + [("runs.csv", r) for r in rows]:
        want = {"program_version": p["version"], "commit": p["commit"], "kernel": p["sample_kernel"]}
        for key, value in want.items():
            if r.get(key) != value:
                fail("%s %s: %s is %r, provenance.json says %r" % (where, r.get("id"), key, r.get(key), value))
        if r.get("problem_sha256") not in problems:
            fail("%s %s: problem_sha256 %r is no copied problem's (%s)" % (where, r.get("id"), r.get("problem_sha256"), sorted(problems)))
        for key in ["problem", "problem_version", "solver_options"]:
            if r.get(key) in (None, ""):
                fail("%s %s: no %s" % (where, r.get("id"), key))
        if where != "runs.csv" and not r["run"].get("options"):
            fail("%s %s: no solver options in the run record" % (where, r.get("id")))
    print("ok: %d bench records name the program, kernel and problem hash" % len(records))

summary = os.path.join(folder, "summary.json")
if os.path.exists(summary):
    s = json.load(open(summary))
    runs = json.load(open(os.path.join(folder, "runs.json")))
    for point in s["sweep_points"]:
        for entry in point["solvers"]:
            mine = [r["record"] for r in runs["runs"] if r["sweep_point"] == point["sweep_point"] and r["label"] == entry["label"]]
            if entry["runs"] != len(mine):
                fail("point %d %s: %d runs, runs.json has %d" % (point["sweep_point"], entry["label"], entry["runs"], len(mine)))
            feasible = [r for r in mine if r["feasible"]]
            key = (lambda r: (number(r["best_objective"]), r["run_index"])) if feasible else (lambda r: (number(r["max_violation"]), r["run_index"]))
            best = min(feasible or mine, key=key)
            b = entry["best"]
            for ours, theirs in [("run_index", "run_index"), ("status", "status"), ("feasible", "feasible"),
                                 ("objective_evaluations", "objective_evaluations")]:
                if b[ours] != best[theirs]:
                    fail("point %d %s: best %s %s, runs.json %s" % (point["sweep_point"], entry["label"], ours, b[ours], best[theirs]))
            if number(b["objective"]["value"]) != number(best["best_objective"]) or b["objective"]["unit"] != runs["objective_unit"]:
                fail("point %d %s: best objective %s, runs.json %s" % (point["sweep_point"], entry["label"], b["objective"], best["best_objective"]))
        a = point["agreement"]
        if a["verdict"] not in ("yes", "no", "n/a", "not run") or a["tolerance"] <= 0:
            fail("point %d: agreement %s" % (point["sweep_point"], a))
print("ok: provenance of %s (%d inputs) checked" % (folder, len(p["inputs"])))
