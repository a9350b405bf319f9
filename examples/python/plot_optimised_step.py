#!/usr/bin/env python3
"""Optimise a swing step with a study, read its records back and plot the
optimised step against the paper's (notebook style: run it, or paste
the cells into a notebook).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_optimised_step.py \
        [--study data/studies/default.yaml] [--output results/python_example] [--quick]

Plots with matplotlib when it is installed, else with gnuplot, else skips
plotting (the figures are printed either way)."""
import argparse
import os
import shutil
import subprocess
import sys

import numpy as np

import landergait as lg

# %% A small study for --quick (the paper's step, 60 samples, SLSQP only).
QUICK = """
name: python_example
lander: embedded
problem: {type: swing_via_points, leg: 1, via_points: 3, duration: 100, step_length: 0.1,
          samples: 60, limit_samples: 10}
energy: {metric: positive_work}
solvers: [{name: nlopt:slsqp, max_evaluations: 200}]
jobs: 1
"""

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--study", help="a study file (default: the quick study above)")
parser.add_argument("--output", default="results/python_example", help="results folder")
parser.add_argument("--quick", action="store_true", help="the quick study (also the default without --study)")
args = parser.parse_args()

# %% Run the study and read its records.
if args.study and not args.quick:
    study = lg.load_study(args.study)
else:
    study = lg.parse_study(QUICK, "quick study")
lg.check_study(study)
# The study's own folder inside --output: the plot written beside it must not
# make a rerun's folder "not empty (not written by lander-gait)".
results = os.path.join(args.output, "study")
summary = lg.run_study(study, results, progress=lambda line: print(line, flush=True))
records = lg.read_runs(results)
best = lg.best_run(records)
if best is None:
    sys.exit("no feasible run: nothing to plot")
paper = records["reference_runs"][0]

# %% Re-evaluate both steps with the time series, exactly as the study did.
evaluator = lg.LegEnergyEvaluator(study.lander, study.leg, metric=study.metric, time_series=True)
steps = {"paper": study.path(np.array(paper["x"])), "optimised": study.path(np.array(best["record"]["best_x"]))}
reports = {name: evaluator.evaluate(path, samples=study.samples) for name, path in steps.items()}
print(f"paper step: {reports['paper'].total:.6f} J")
print(f"optimised step: {reports['optimised'].total:.6f} J ({best['label']}, {study.metric}, leg {study.leg})")
for name, path in steps.items():
    print(f"  {name} via points:", ", ".join(f"({v.time:.2f} s, {v.forward:.4f} m, {v.height:.4f} m)"
                                            for v in path.via_points))

# %% Plot: the foot path in the step frame, and the actuator power.
os.makedirs(args.output, exist_ok=True)
png = os.path.join(args.output, "optimised_step.png")
samples = {name: path.sample(study.samples) for name, path in steps.items()}
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
if plt is not None:
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 7))
    for name, style in (("paper", "--"), ("optimised", "-")):
        s = samples[name]
        ax1.plot(s["position"][:, 0], s["position"][:, 2], style, label=name)
        power = reports[name].series["power"]
        for j in range(3):
            ax2.plot(reports[name].series["time"], power[:, j], style, label=f"{name} b{j + 1}")
    ax1.set(xlabel="forward x [m]", ylabel="height z [m]", title="foot path (step frame)")
    ax2.set(xlabel="time [s]", ylabel="power [W]", title="actuator power")
    ax1.legend()
    ax2.legend(ncol=2, fontsize="small")
    fig.tight_layout()
    fig.savefig(png)
    print("wrote", png)
elif shutil.which("gnuplot"):
    data = os.path.join(args.output, "optimised_step.dat")
    with open(data, "w", encoding="utf-8") as f:
        for name in ("paper", "optimised"):
            s, series = samples[name], reports[name].series
            for i in range(len(s["t"])):
                f.write(f"{s['position'][i, 0]} {s['position'][i, 2]} {series['time'][i]} "
                        + " ".join(str(series["power"][i, j]) for j in range(3)) + "\n")
            f.write("\n\n")
    script = f"""set terminal pngcairo size 700,700
set output '{png}'
set multiplot layout 2,1
set title 'foot path (step frame)'; set xlabel 'forward x [m]'; set ylabel 'height z [m]'
plot '{data}' index 0 using 1:2 with lines dt 2 title 'paper', '' index 1 using 1:2 with lines title 'optimised'
set title 'actuator power'; set xlabel 'time [s]'; set ylabel 'power [W]'
plot for [j=4:6] '{data}' index 0 using 3:j with lines dt 2 title sprintf('paper b%d', j-3), \\
     for [j=4:6] '' index 1 using 3:j with lines title sprintf('optimised b%d', j-3)
unset multiplot
"""
    run = subprocess.run(["gnuplot"], input=script, text=True, capture_output=True)
    print("wrote", png) if run.returncode == 0 else print("gnuplot failed, no plot:", run.stderr.strip())
else:
    print("neither matplotlib nor gnuplot found: no plot")
