#!/usr/bin/python3
"""Ghassemi et al. (2008) Table 1 with the rock (the ghassemi_poroelastic scene): an open fracture of
aperture w0 leaking into the matrix (Darcy), the pore pressure swelling the rock (Biot alpha = 1) and
closing the fracture, two-way coupled (fixed-point passes), at t = 0.05 yr.

The reference, Ghassemi et al. (2008), Eq. 7.42: w = w0 - (2 eta K1 / G) sqrt(cD t / pi) (L^2 - x^2),
eta = (1 - 2 nu) / (2 (1 - nu)), K1 = 12 mu qL0 / w0^3, qL0 = m q0 / (2 L), with their varying-aperture
flow dp/dx = -12 mu (q0 - 2 qL0 x) / w^3, p(L) = 0 (VERIFICATION.md). It is one-way: it takes the pore
pressure from the leak-off part K1 of the fracture pressure only, so this two-way model, whose pore
pressure follows the whole fracture pressure, is not expected to reproduce it (VERIFICATION.md:
"report the comparison; gate on convergence"), but it is a lower estimate of the effect: the
contraction at the well and the rise of the well pressure it causes must be at least what Eq. 7.42
gives with the leak-off this run has (m = leak-off rate / q0 at t).

Asserted: the aperture at the injection point contracts by at least the Eq. 7.42 figure; the
contraction converges under refinement of the mesh and the step together (h = 40, 20, 10 m with dt
proportional to h^2; observed orders of the contraction and of the well pressure printed, the
pressure's asserted); the well pressure rises over the constant-aperture run with Darcy leak-off
(-effects_poroelastic off, whose aperture must stay w0) by at least the Eq. 7.42 rise; with the same
leak-off the pressure lies above the constant-aperture one wherever the fracture contracts; the extent
of the contraction, a regression check against its stored value; the mass balance."""
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from checks import check, failures  # noqa: E402

hydrofrac, scene = sys.argv[1], sys.argv[2]
geo_template = open(os.path.join(os.path.dirname(scene), "ghassemi_poroelastic.geo")).read()
W0, Q0, MU, L, CD, NU, G = 1e-3, 1e-4, 1e-3, 1000.0, 2.2e-5, 0.185, 27.5e9  # Table 1, as in the scene
P0 = 12 * MU * L * Q0 / W0 ** 3
T = 1.57788e6  # 0.05 yr
work = tempfile.mkdtemp(prefix="hydrofrac_ghassemi_poro_")


def run(h, ratio, steps, extra=()):
    geo = os.path.join(work, f"level_{h}.geo")
    level = re.sub(r"^h = [0-9.]+; r = [0-9.]+;", f"h = {h}; r = {ratio};", geo_template, flags=re.M)
    assert level != geo_template or h == 10, "the .geo's level line was not found"
    open(geo, "w").write(level)
    out = os.path.join(work, f"out_{h}_{steps}_{len(extra)}")
    done = subprocess.run([hydrofrac, "-scene", scene, "-mesh_file", geo, "-couple_dt", repr(T / steps),
                           "-time_end", repr(T), "-output_fields_interval", repr(T), "-output_dir", out,
                           "-output_progress_interval", "0", "-output_plots", "0", *extra],
                          capture_output=True, text=True, timeout=600)
    print(done.stdout[-700:], done.stderr[-700:])
    assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
    return out, rows


def leakoff_fraction(rows):
    """m of Eq. 7.42: the leak-off rate over the last step, a fraction of q0."""
    t0, t1 = float(rows[-2]["time"]), float(rows[-1]["time"])
    return (float(rows[-1]["leaked_volume"]) - float(rows[-2]["leaked_volume"])) / (t1 - t0) / Q0


ETA = (1 - 2 * NU) / (2 * (1 - NU))


def eq742_contraction(m, x=0.0):
    """Delta w / w0 of Eq. 7.42 at t = T."""
    k1 = 12 * MU * (m * Q0 / (2 * L)) / W0 ** 3
    return 2 * ETA * k1 / G * math.sqrt(CD * T / math.pi) * (L ** 2 - x ** 2) / W0


def eq742_pressure_rise(m):
    """p(0) with the Eq. 7.42 aperture at t = T over p(0) at w0, the same uniform leak-off m in both
    (Ghassemi et al. 2008: dp/dx = -12 mu (q0 - 2 qL0 x) / w^3, p(L) = 0). At 6 months and m = 0.5 the
    same integral gives their 0.9184 p0 against 0.75 p0 (VERIFICATION.md)."""
    x = np.linspace(0.0, L, 20001)
    q = Q0 - m * Q0 * x / L
    return np.trapz(q / (W0 * (1 - eq742_contraction(m, x))) ** 3, x) / np.trapz(q / W0 ** 3, x)


def profile(out):
    """Fracture pressure per fracture edge, ordered along x."""
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        cracks, xy, pre = f["mesh/cracks"][:], f["mesh/xy"][:], f["mesh/crack_preexisting"][:]
        last = f[sorted(k for k in f if k.startswith("frame"))[-1]]
        pressure, aperture = last["fracture_pressure"][:], last["crack_aperture"][:]
    mid = 0.5 * (xy[cracks[:, 0]] + xy[cracks[:, 1]])
    on = np.where(pre == 1)[0]
    on = on[np.argsort(mid[on, 0])]
    return mid[on, 0], pressure[on], aperture[on]


levels = [(40, 1.69, 4), (20, 1.3, 16), (10, 1.14, 64)]
closure, well_pressure = [], []
for h, ratio, steps in levels:
    out, rows = run(h, ratio, steps)
    last = rows[-1]
    closure.append(1 - float(last["well_opening"]) / W0)
    well_pressure.append(float(last["injection_pressure"]))
    balance = max(float(r["mass_balance_error"]) for r in rows)
    finite = all(math.isfinite(float(v)) for r in rows for v in r.values() if v not in ("", None))
    m = leakoff_fraction(rows)
    print(f"h = {h} m, {steps} steps: w/w0 at the well {1 - closure[-1]:.5f} (contraction {closure[-1]:.5f}), "
          f"p(0) = {well_pressure[-1] / P0:.5f} p0, leak-off m = {m:.4f}, mass balance {balance:.1e}")
    check(eq742_contraction(m) < closure[-1] < 1,
          f"h = {h} m: the aperture at the injection point contracts by {closure[-1]:.4f} of w0, at least the "
          f"one-way Eq. 7.42 figure {eq742_contraction(m):.4f} (Ghassemi et al. 2008, m = {m:.4f}), and stays open")
    check(finite and balance < 1e-9, f"h = {h} m: finite series, mass balance {balance:.1e} (tolerance 1e-9)")
    if h == 20:
        poro_out, poro_rows = out, rows

d_closure = [closure[1] - closure[0], closure[2] - closure[1]]
d_pressure = [well_pressure[1] - well_pressure[0], well_pressure[2] - well_pressure[1]]
closure_order = math.log2(abs(d_closure[0] / d_closure[1]))
pressure_order = math.log2(abs(d_pressure[0] / d_pressure[1]))
print(f"contraction at the well: {closure[0]:.6f}, {closure[1]:.6f}, {closure[2]:.6f} (changes {d_closure[0]:+.2e}, "
      f"{d_closure[1]:+.2e}; observed order {closure_order:.2f})")
print(f"well pressure / p0: {well_pressure[0] / P0:.5f}, {well_pressure[1] / P0:.5f}, {well_pressure[2] / P0:.5f} "
      f"(observed order {pressure_order:.2f})")
check(abs(d_closure[1]) < abs(d_closure[0]) and abs(d_closure[1]) < 1e-2 * closure[2],
      f"the contraction converges: last change {abs(d_closure[1]):.2e} < first {abs(d_closure[0]):.2e} and "
      f"< 1 % of {closure[2]:.4f}")
check(1.5 < pressure_order < 2.5, f"well pressure converges at order {pressure_order:.2f} (2 expected, +-0.5)")

# Constant aperture, Darcy leak-off (-effects_poroelastic off): the rock is not loaded, w stays w0 (to the
# round-off of the elastic solve). Its leak-off follows its own, lower pressure, so it is not the same.
const_out, const_rows = run(20, 1.3, 16, ("-effects_poroelastic", "off"))
x, p_poro, w_poro = profile(poro_out)
_, p_const, w_const = profile(const_out)
inside = x < L
check(float(np.max(np.abs(w_const / W0 - 1))) < 1e-9,
      f"poroelastic off: the aperture stays w0 (worst {float(np.max(np.abs(w_const / W0 - 1))):.1e}, tolerance 1e-9)")
rise = eq742_pressure_rise(leakoff_fraction(poro_rows))
check(p_poro[0] > rise * p_const[0], f"the contraction raises the well pressure: p(0)/p0 {p_poro[0] / P0:.4f} against "
      f"{p_const[0] / P0:.4f} at constant aperture (Darcy leak-off in both), {p_poro[0] / p_const[0]:.4f} x, at least "
      f"the one-way rise of Eq. 7.42 with the run's leak-off, {rise:.4f} x (Ghassemi et al. 2008)")
ratio = p_poro[inside] / p_const[inside]
crossing = x[inside][np.argmax(ratio < 1)] if np.any(ratio < 1) else L
print(f"against that run the ratio goes from {ratio[0]:.4f} at the well to {ratio[-1]:.4f} at the tip, below 1 beyond "
      f"x = {crossing:.0f} m: the higher pressure leaks more near the well and sends less fluid on")
# With the same leak-off (Ghassemi et al. 2008, Fig. 14): the flux this run carries, q = -(w^3 / 12 mu) dp/dx, through a
# fracture of aperture w0. The contracted fracture needs the higher pressure everywhere.
w_mean = np.append(0.5 * (w_poro[1:] + w_poro[:-1]), w_poro[-1])
drop = np.append(p_poro[:-1] - p_poro[1:], p_poro[-1])  # the last half edge to p(L) = 0
p_same = np.cumsum(((w_mean / W0) ** 3 * drop)[::-1])[::-1]
closing = inside & (w_poro < W0)
lowest = float(np.min(p_poro[closing] / p_same[closing]))
print(f"w/w0 from {float(np.min(w_poro)) / W0:.4f} at the well to {float(np.max(w_poro)) / W0:.6f}; it contracts "
      f"over x < {float(np.max(x[closing])):.0f} m, the tip beyond swells (the pore pressure ends there)")
# Eq. 7.42 contracts the whole fracture (Delta w ~ L^2 - x^2 > 0 for x < L); here the tip swells where the
# pore pressure ends, which Eq. 7.42 does not have, so its extent is a regression check, not a reference:
# REGRESSION, stored at commit 4dc8069 (h = 20 m, 16 steps): the last contracting edge at x = 0.97 L; a
# change of more than one edge (the edges there are about 20 m, 0.02 L) fails.
STORED_EXTENT, EDGE = 0.97, 0.02
extent = float(np.max(x[closing])) / L
check(abs(extent - STORED_EXTENT) <= EDGE, f"the fracture contracts over {extent:.3f} of its length (regression: "
      f"{STORED_EXTENT} at 4dc8069, within one edge, {EDGE} L)")
check(lowest > 1.0, f"with the same leak-off the pressure lies above the constant-aperture one wherever the fracture "
      f"contracts: ratio {lowest:.4f} to {float(np.max(p_poro[closing] / p_same[closing])):.4f}")

# Eq. 7.42 beside it, with the leak-off this run has at t and with m = 0.5.
for m in (leakoff_fraction(poro_rows), 0.5):
    predicted = eq742_contraction(m)
    print(f"Eq. 7.42 at 0.05 yr with m = {m:.3f}: contraction {predicted:.4f} of w0 (w/w0 {1 - predicted:.4f}), "
          f"well pressure {eq742_pressure_rise(m):.4f} x that at w0; computed (h = 10 m): contraction {closure[2]:.4f}")
sys.exit(1 if failures else 0)
