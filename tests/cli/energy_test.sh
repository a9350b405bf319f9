#!/bin/bash
# `lander-gait energy` (docs/energy.md, "The energy command"): every input
# form gives the same numbers for the same step, and every trajectory file
# the program writes reads back to the same energy (issue 15, items 2, 3):
#   via points on the command line, a via-point YAML file, a study's results
#   folder (its reference step, its best run), the study's trajectory CSVs
#   and the forces CSV; the study's own exact energy equals the command's.
# Usage: energy_test.sh LANDER_GAIT QUICK_STUDY_YAML OUTPUT_DIR
set -euo pipefail
LG=$1
QUICK=$2
OUT=$3
rm -rf "$OUT"
mkdir -p "$OUT"
cd "$OUT"
# The paper's step (100 s, 0.1 m; forward positions on the min-jerk profile, docs/trajectories.md).
VIA=(--via t=20,forward=0.005792,height=0.02 --via t=40,forward=0.031744,height=0.05 --via "height=0.02,forward=0.094208,t=80")
cat > paper.yaml <<'YAML'
duration: 100
step_length: 0.1
via_points:
  - {time: 20, forward: 0.005792, height: 0.02}
  - {time: 40, forward: 0.031744, height: 0.05, lateral: 0}
  - {time: 80, forward: 0.094208, height: 0.02}
YAML
"$LG" study "$QUICK" -o study > study.log
"$LG" energy --study study --run paper --json study_paper.json
# The reference's old name is refused with the new one named (exit code 2), not taken as an alias.
rc=0; "$LG" energy --study study --run seed > old_name.txt 2>&1 || rc=$?  # old spelling
[ "$rc" -eq 2 ] && grep -q "'seed' is now called 'paper'.*use --run paper" old_name.txt || { echo "FAIL: --run seed gave $rc: $(cat old_name.txt)"; exit 1; }  # old spelling
"$LG" energy --study study --json study_best.json > best.txt
grep -q "friction included: b1: Coulomb" best.txt
"$LG" energy --trajectory study/trajectories/p1_paper.csv --metric positive_work --json csv_paper.json
"$LG" energy --trajectory study/trajectories/p1_nlopt-slsqp.csv --metric positive_work --json csv_best.json
"$LG" energy "${VIA[@]}" --samples 60 --metric positive_work --json via_60.json
"$LG" forces -o forces.csv > forces.txt
grep -q "drive force only, no friction" forces.txt
grep -q "drive + friction (friction included: b1: Coulomb" forces.txt
"$LG" energy --trajectory forces.csv --json forces.json
"$LG" energy "${VIA[@]}" --json via_400.json
"$LG" energy --via-file paper.yaml --json file_400.json
python3 - <<'PY'
import json, sys
def load(f): return json.load(open(f))
bad = []
def same(a, b, rel, what):
    ja, jb = load(a), load(b)
    pairs = [(k, ja["metrics"][k], jb["metrics"][k]) for k in ja["metrics"]] + [("energy", ja["energy"], jb["energy"])]
    for j in range(3):
        for k, v in ja["actuators"][j].items():
            if k != "strut": pairs.append((f"b{j+1}.{k}", v, jb["actuators"][j][k]))
    floor = 1e-12 * ja["metrics"]["absolute_work"]  # J: values that are zero up to round-off (a strut's negative work)
    for k, x, y in pairs:
        if abs(x - y) > rel * max(abs(x), abs(y)) + floor:
            bad.append(f"{what}: {k}: {a} {x!r} vs {b} {y!r}")
    if ja["leg"] != jb["leg"] or ja["samples"] != jb["samples"]: bad.append(f"{what}: leg or samples differ")
same("study_paper.json", "csv_paper.json", 1e-12, "study reference vs its trajectory CSV")
same("study_paper.json", "via_60.json", 1e-9, "study reference vs --via")
same("study_best.json", "csv_best.json", 1e-12, "study best run vs its trajectory CSV")
same("forces.json", "via_400.json", 1e-9, "forces CSV vs --via")
same("via_400.json", "file_400.json", 1e-12, "--via vs --via-file")
runs = load("study/runs.json")
paper = runs["reference_runs"][0]["exact_energy"]
mine = load("study_paper.json")
if mine["metric"] != "positive_work" or abs(mine["energy"] - paper) > 1e-12 * abs(paper):
    bad.append(f"study's exact paper energy {paper!r} vs energy --study {mine['energy']!r} ({mine['metric']})")
if abs(mine["metrics"]["positive_work"] - paper) > 1e-12 * abs(paper): bad.append("metrics.positive_work differs from the study's")
print("\n".join(bad) if bad else "energy: every input form and round trip agrees")
sys.exit(1 if bad else 0)
PY
