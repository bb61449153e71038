"""What the command-line test scripts share: each check prints ok or FAIL with what it measured, and
the script exits non-zero when any failed (sys.exit(1 if failures else 0))."""

failures = []


def check(condition, text):
    print(("ok   " if condition else "FAIL ") + text)
    if not condition:
        failures.append(text)


def run_scene(hydrofrac, scene, *options, prefix="hydrofrac_", timeout=900, tail=1500):
    """Runs a scene quietly into a fresh folder; returns the folder, the series rows and a column
    reader (col("time") -> numpy array). Fails the script when the run does not exit 0."""
    import csv
    import subprocess
    import tempfile

    import numpy as np

    out = tempfile.mkdtemp(prefix=prefix)
    done = subprocess.run([hydrofrac, "-scene", scene, "-output_dir", out, "-output_progress_interval", "0",
                           "-output_plots", "0", *options], capture_output=True, text=True, timeout=timeout)
    print(done.stdout[-tail:], done.stderr[-tail:])
    assert done.returncode == 0, f"hydrofrac exited {done.returncode}"
    rows = list(csv.DictReader(open(f"{out}/series.csv")))
    return out, rows, lambda name: np.array([float(r[name]) for r in rows])


def check_balances(rows, col, mass_tolerance=1e-9, energy_tolerance=0.05):
    """What every coupled propagation run must keep: finite series, the flow's mass balance and the
    energy balance with the fluid's work, at every step."""
    import numpy as np

    check(np.all(np.isfinite(np.array([[float(v) for v in r.values()] for r in rows]))), "every series value is finite")
    mass = np.max(np.abs(col("mass_balance_error")))
    check(mass < mass_tolerance, f"flow mass balance at every step: worst {mass:.2e} (tolerance {mass_tolerance:g})")
    energy = np.max(np.abs(col("energy_balance_error")))
    check(energy < energy_tolerance,
          f"energy balance with the fluid's work: worst {energy:.2e} (tolerance {energy_tolerance:g})")
