#!/usr/bin/env python3
"""Derives the reference lander's auxiliary Hooke frames from its design
choices (docs/reference-lander.md) and writes data/reference_lander.yaml.
Plain Python, no packages: the numbers are few."""
import math, sys

tilt = math.radians(21.0)
horizontal_out = (math.cos(tilt), math.sin(tilt), 0.0)   # world horizontal outward, in O0
down = (math.sin(tilt), -math.cos(tilt), 0.0)            # world down, in O0
reach, depth = 1.0, 1.2                                  # m, foot from U1: outward, below
foot = tuple(reach * h + depth * d for h, d in zip(horizontal_out, down))

def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def add(a, b): return tuple(x + y for x, y in zip(a, b))
def mul(s, a): return tuple(s * x for x in a)
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def unit(a): n = math.sqrt(dot(a, a)); return mul(1.0 / n, a)

B1 = 1.0
L = math.sqrt(dot(foot, foot))
t1 = math.atan2(foot[1], foot[0]); t2 = math.atan2(-foot[2], math.hypot(foot[0], foot[1]))
c1, s1, c2, s2 = math.cos(t1), math.sin(t1), math.cos(t2), math.sin(t2)
X2 = (c1*c2, s1*c2, -s2); Y2 = (-c1*s2, -s1*s2, -c2); Z2 = (-s1, c1, 0.0)
balls = {"aux_left": (0.0, -0.06, -0.04), "aux_right": (0.0, 0.06, -0.04)}   # in O3
hookes = {"aux_left": (0.0, -0.30, 0.30), "aux_right": (0.0, -0.30, -0.30)}  # in O0
Z0 = (0.0, 0.0, 1.0)
out = {}
for side in ("aux_left", "aux_right"):
    b = balls[side]
    S = add(add(mul(B1 + b[0], X2), mul(b[1], Y2)), mul(b[2], Z2))
    U = hookes[side]
    x = unit(sub(S, U))
    z = unit(sub(Z0, mul(dot(Z0, x), x)))
    y = cross(z, x)
    rows = [[x[i], y[i], z[i]] for i in range(3)]  # columns x, y, z
    out[side] = (U, rows, math.sqrt(dot(sub(S, U), sub(S, U))))

def v(a): return "[" + ", ".join(f"{c:.15g}" for c in a) + "]"
def m(r): return "[" + ", ".join(v(row) for row in r) + "]"
text = open(sys.argv[1]).read()
text = text.replace("@HOME_FOOT@", v(foot)).replace("@TILT@", f"{tilt:.17g}")
for side in ("aux_left", "aux_right"):
    U, rows, length = out[side]
    text = text.replace(f"@{side.upper()}_POSITION@", v(U)).replace(f"@{side.upper()}_ROTATION@", m(rows))
    print(f"# {side}: home length {length:.6f} m", file=sys.stderr)
print(f"# main: home length {L:.6f} m, theta1 {t1:.6f} rad", file=sys.stderr)
open(sys.argv[2], "w").write(text)
