#!/usr/bin/env python3
"""Writes loads/stance-synthetic.json, the default stance loads (our own synthetic curves).

Why the curves are built as they are:
* Every curve is a cubic B-spline sum sampled at the knots 0, 1, ..., 100 %. Such a
  function lies in the space of not-a-knot cubic splines on those knots, so the reader's
  spline reproduces it exactly (to the 10 printed digits): no ringing, C^2 over the whole
  stance, and force curves that never dip below zero.
* Forces use B-splines of width 4 % whose coefficients are 0 near both ends, so each
  force is exactly 0 (value, slope and curvature) on [0, 2] % and [98, 100] %: outside
  policy "zero" then makes no jump and no kink at 0 % or 100 %.
* Force shapes are beta-like bumps (onset, peak, end per site) scaled so that the
  curve's maximum is the peak of thesis Table 4.5.1 exactly.
* Angles use B-splines of width 20 % through a few control values (shapes of the
  published gait curves), then an affine map puts min and max at the stated range.
* No torque curves: the file declares "torques": "inverse-dynamics", so the verifier
  derives, for whatever model it verifies, the torques that make these angles happen
  under these forces. (torque_fn below, the quasi-static balance of the forces about
  each joint, tau_j = -sum_s d_js F_s with d_js from thesis A_x, is printed only, as a
  hand check of the derived torques' size.)
* Penetrations, for the verifier's tissue case alone, are the force shapes scaled so
  that each site reaches the default tissue law's reference strain (0.6 of its Table
  4.5.1 thickness) at its peak: exact splines too, and never negative.
Run from the repository root: python3 loads/tools/make_stance_synthetic.py
"""
import math

N = 101                       # knots at 0..100 %
X = [float(k) for k in range(N)]


def bspline(u):
    """Uniform cubic B-spline, support [-2, 2]."""
    a = abs(u)
    if a >= 2:
        return 0.0
    if a >= 1:
        return (2 - a) ** 3 / 6
    return (4 - 6 * a * a + 3 * a ** 3) / 6


def spline_fn(coeffs, h):
    """f(x) = sum_j c_j B((x - j h) / h) for coeffs {j: c_j}."""
    def f(x):
        j0 = math.floor(x / h)
        return sum(coeffs.get(j, 0.0) * bspline((x - j * h) / h) for j in range(j0 - 2, j0 + 3))
    return f


def extremes(f):
    """Min and max of f over [0, 100] by dense sampling refined by golden section."""
    xs = [i * 0.01 for i in range(10001)]
    ys = [f(x) for x in xs]
    out = []
    for sign in (-1, 1):
        i = max(range(len(xs)), key=lambda k: sign * ys[k])
        a, b = max(0.0, xs[i] - 0.01), min(100.0, xs[i] + 0.01)
        g = (math.sqrt(5) - 1) / 2
        for _ in range(80):
            c, d = b - g * (b - a), a + g * (b - a)
            if sign * f(c) > sign * f(d):
                b = d
            else:
                a = c
        out.append(max(sign * f((a + b) / 2), sign * ys[i]) * sign)
    return out


def beta(a, b, mode, q):
    """Bump on [a, b] with its peak at `mode`: t^p (1-t)^q, p chosen for the mode."""
    tm = (mode - a) / (b - a)
    p = q * tm / (1 - tm)
    def g(x):
        if x <= a or x >= b:
            return 0.0
        t = (x - a) / (b - a)
        return t ** p * (1 - t) ** q
    return g


def force_curve(g, peak):
    coeffs = {j: g(float(j)) for j in range(4, 97)}   # 0 where a B-spline would touch x=1 or x=99
    f = spline_fn(coeffs, 1.0)
    _, hi = extremes(f)
    s = peak / hi
    return spline_fn({j: c * s for j, c in coeffs.items()}, 1.0)


def angle_curve(points, lo, hi):
    """Control values at %, interpolated linearly, smoothed by width-20 % B-splines
    (knots every 5 %), then mapped affinely onto [lo, hi]."""
    def lin(x):
        for (x0, y0), (x1, y1) in zip(points, points[1:]):
            if x0 <= x <= x1:
                return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        return points[0][1] if x < points[0][0] else points[-1][1]
    coeffs = {j: lin(5.0 * j) for j in range(-1, 22)}
    f = spline_fn(coeffs, 5.0)
    fmin, fmax = extremes(f)
    k = (hi - lo) / (fmax - fmin)
    return lambda x: lo + (f(x) - fmin) * k


# Table 4.5.1 peaks (N) and the loading pattern: heel first, then the metatarsal heads
# from lateral to medial, the first toe last. (onset %, peak %, end %, tail exponent)
SITES = [
    ("TCN", 442.35, (0.0, 17.0, 62.0, 2.6)),
    ("5T", 180.25, (5.0, 70.0, 89.0, 1.0)),
    ("4T", 154.96, (7.0, 72.0, 91.0, 1.0)),
    ("3T", 165.40, (9.0, 74.0, 93.0, 1.0)),
    ("2T", 146.70, (11.0, 76.0, 95.0, 1.0)),
    ("1T", 37.43, (15.0, 79.0, 96.0, 1.0)),
    ("MP", 92.16, (30.0, 87.0, 97.0, 1.0)),
]
# The metatarsal heads take load soon after the heel (foot flat, ~15 %) and carry it
# to push-off: an early shoulder (weight EARLY) plus the late main bump.
EARLY = 0.25


def site_shape(name, a, m, b, q):
    late = beta(a, b, m, q)
    if name in ("TCN", "MP"):
        return late
    early = beta(a, a + 70.0, a + 20.0, 2.0)
    return lambda x: EARLY * early(x) + late(x)


forces = {name: force_curve(site_shape(name, a, m, b, q), peak) for name, peak, (a, m, b, q) in SITES}

# Forward distances (m) from each joint to the sites it carries, in the thesis's
# Salathe frame (x forward from the talus load point = TC): metatarsal heads at A_x
# row 1 (13.71, 14.61, 13.95, 12.66, 11.80 cm for rays 1-5), tarsometatarsal joints at
# row 2 (7.70 ray 1, 6.99 ray 3, 5.77 ray 4, 5.07 ray 5), TT at row 4 (3.44), MP at the
# first metatarsal head, the first-toe site half-way along the 6.00 cm toe (16.71 cm),
# the heel site 5.0 cm behind TC (estimate: the thesis gives no number).
SITE_X = {"TCN": -0.050, "1T": 0.1371, "2T": 0.1461, "3T": 0.1395, "4T": 0.1266, "5T": 0.1180, "MP": 0.1671}
JOINT_X = {"TC": 0.0, "TT": 0.0344, "1T": 0.0770, "3T": 0.0699, "4T": 0.0577, "5T": 0.0507, "MP": 0.1371}
CARRIES = {"TC": ["TCN", "1T", "2T", "3T", "4T", "5T", "MP"], "TT": ["1T", "2T", "3T", "4T", "5T", "MP"],
           "1T": ["1T", "MP"], "3T": ["3T"], "4T": ["4T"], "5T": ["5T"], "MP": ["MP"]}
HEEL_LATERAL_OF_TCN_AXIS = 0.010   # m (estimate)


def torque_fn(joint):
    if joint == "TCN":
        # Vertical heel force lateral of the subtalar axis everts; the balancing
        # (inverting) moment is positive, as inversion is the positive TCN angle.
        return lambda x: HEEL_LATERAL_OF_TCN_AXIS * forces["TCN"](x)
    d = {s: SITE_X[s] - JOINT_X[joint] for s in CARRIES[joint]}
    return lambda x: -sum(d[s] * forces[s](x) for s in CARRIES[joint])


# Angle control values (deg) shaped like the published stance curves; positive =
# dorsiflexion (TC, TT, tarsometatarsal), inversion (TCN), extension (MP).
ANGLES = {
    "TC": ([(0, -1), (8, -4), (25, 3), (50, 9), (75, 16), (88, 12), (100, 0)], -4.0, 16.0),
    "TCN": ([(0, 2), (15, -7), (40, -4), (70, 3), (90, 10), (100, 13)], -7.0, 13.0),
    "TT": ([(0, 0), (20, -3), (60, 1), (90, 5), (100, 4)], -3.0, 5.0),
    "1T": ([(0, 0), (30, -2), (70, 1), (95, 3), (100, 3)], -2.0, 3.0),
    "3T": ([(0, 0), (35, -2), (75, 1), (95, 2.5), (100, 2.5)], -2.0, 2.5),
    "4T": ([(0, 0), (35, -2.5), (75, 1), (95, 2), (100, 2)], -2.5, 2.0),
    "5T": ([(0, 0), (30, -3), (70, 0.5), (95, 2), (100, 2)], -3.0, 2.0),
    "MP": ([(0, 0), (50, 0), (65, 3), (80, 11), (92, 21), (100, 30)], 0.0, 30.0),
}
ORDER_J = ["TC", "TCN", "TT", "1T", "3T", "4T", "5T", "MP"]
# Table 4.5.1 tissue thickness (m) and the default tissue law's reference strain.
THICKNESS = {"TCN": 0.018, "1T": 0.013, "2T": 0.013, "3T": 0.013, "4T": 0.013, "5T": 0.013, "MP": 0.005}
REFERENCE_STRAIN = 0.6
ORDER_S = ["TCN", "1T", "2T", "3T", "4T", "5T", "MP"]


def num(v):
    s = "%.10g" % v
    return "0" if float(s) == 0 else s


def curve_json(f, unit, outside, source, indent):
    pct = ", ".join(num(x) for x in X)
    val = ", ".join(num(f(x)) for x in X)
    i = indent
    return ("{\n%s  \"unit\": \"%s\",\n%s  \"outside\": \"%s\",\n%s  \"source\": %s,\n"
            "%s  \"percent\": [%s],\n%s  \"value\": [%s]\n%s}") % (
        i, unit, i, outside, i, source, i, pct, i, val, i)


def q(s):
    return '"' + s.replace('\\', '\\\\').replace('"', '\\"') + '"'


def main():
    desc = ("SYNTHETIC stance loads written for footmbs, not measured. Smooth C2 curves over 0-100 % of "
            "stance (0 % heel strike, 100 % toe-off), shaped to published figures: per-site peak vertical "
            "forces exactly those of thesis Table 4.5.1 (TCN 442.35 N, 1T 37.43, 2T 146.70, 3T 165.40, "
            "4T 154.96, 5T 180.25, MP 92.16); loading order heel first, then the metatarsal heads from "
            "lateral (5T) to medial (1T), the first toe (MP) last; the total vertical force has the double "
            "hump of walking; joint angles in the ranges of real gait (ankle TC -4..16 deg, subtalar TCN "
            "-7..13 deg, MP rising to 30 deg at toe-off, midfoot and tarsometatarsal joints a few degrees); "
            "no torque curves: \"torques\": \"inverse-dynamics\" makes the verifier derive, for the model it "
            "verifies, the torques that make these angles happen under these forces; penetrations (for the "
            "tissue case only) are the force shapes reaching 0.6 of each site's Table 4.5.1 thickness at its "
            "peak. Generated by loads/tools/make_stance_synthetic.py; see docs/loads.md.")
    sources = [
        "Scott & Winter 1993, per-site force curves over stance (shapes only); thesis Table 4.5.1 (peaks)",
        "Scott & Winter 1991/1993, joint angle and moment graphs (shapes and ranges only)",
        "thesis section 4.1, A_x (moment arms); heel 5.0 cm behind TC and 1.0 cm lateral of the TCN axis: estimates",
        "stance duration 0.79 s: first right stance of OpenSim subject01_walk1 (0.618-1.409 s)",
    ]
    out = ["{", '  "$schema": "../schema/loads.schema.json",', '  "name": "stance-synthetic",',
           '  "synthetic": true,', '  "description": %s,' % q(desc),
           '  "sources": [\n    ' + ",\n    ".join(q(s) for s in sources) + "\n  ],",
           '  "stance_duration": {"value": 0.79, "unit": "s"},', '  "torques": "inverse-dynamics",',
           '  "body_mass": {"value": 72.8, "unit": "kg", "source": "OpenSim subject01_walk1 (whose stance duration '
           'these loads take): mean vertical force of both feet over two whole right cycles, 714 N, over g"},',
           '  "joints": {']
    jl = []
    for j in ORDER_J:
        pts, lo, hi = ANGLES[j]
        a = curve_json(angle_curve(pts, lo, hi), "deg", "hold",
                       q("synthetic, shaped like the published %s angle over stance; range %g..%g deg" % (j, lo, hi)), "      ")
        jl.append('    "%s": {\n      "angle": %s\n    }' % (j, a))
    out.append(",\n".join(jl))
    out.append("  },")
    out.append('  "sites": {')
    sl = []
    for s in ORDER_S:
        peak = dict((n, p) for n, p, _ in SITES)[s]
        g = curve_json(forces[s], "N", "zero", q("synthetic; peak %.2f N = thesis Table 4.5.1" % peak), "      ")
        depth = REFERENCE_STRAIN * THICKNESS[s] * 1e3 / peak
        pen = curve_json(lambda x, f=forces[s]: depth * f(x), "mm", "zero",
                         q("synthetic: the force shape, %.2f mm (0.6 of the %.1f mm tissue) at its peak" %
                           (REFERENCE_STRAIN * THICKNESS[s] * 1e3, THICKNESS[s] * 1e3)), "      ")
        sl.append('    "%s": {\n      "grf": %s,\n      "penetration": %s\n    }' % (s, g, pen))
    out.append(",\n".join(sl))
    out.append("  }")
    out.append("}")
    with open("loads/stance-synthetic.json", "w") as fh:
        fh.write("\n".join(out) + "\n")
    # The figures the file is meant to have, for the person tuning the shapes.
    tot = [sum(forces[s](x / 10) for s in ORDER_S) for x in range(1001)]
    peaks = [(i / 10, tot[i]) for i in range(1, 1000) if tot[i] > tot[i - 1] and tot[i] >= tot[i + 1]]
    dips = [(i / 10, tot[i]) for i in range(1, 1000) if tot[i] < tot[i - 1] and tot[i] <= tot[i + 1]]
    print("total peaks", peaks, "dips", dips)
    print("TC torque min", min(torque_fn("TC")(x / 10) for x in range(1001)))


main()
