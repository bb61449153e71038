#!/usr/bin/python3
"""Turning toward the largest compressive stress (issue 17, item 2): the kgd_turning scene, a pressurised
notch (a0 = 0.1 m) at 60 degrees to sigma_H = 0.8 MPa (sigma_h = 0.5 MPa) in rock that breaks anywhere
round it (1 cm unstructured triangles, 2.5 mm at the tips), fed by the K-vertex fluid of the kgd scenes,
to 0.02 s. Checked, with the closed forms of tools/python/fracture_paths.py (first the forms themselves:
pure mode II kinks by -70.53 deg, and the initiation pressure meets the criterion to 1e-9):
  - the run completes (the confinement holds the notch shut at first: no guard stop);
  - the kink: the mean over both wings of the direction from the tip to the broken elements within
    0.3 a0, against the maximum-tangential-stress angle (Erdogan and Sih 1963) for the notch's K_I and
    K_II at the criterion's own initiation pressure, within 10 degrees (the issue's tolerance);
  - past the kink the path keeps turning toward sigma_H: its direction at 1.5-2.5 a0 from the tip lies
    between the kink's and sigma_H's;
  - it ends parallel to sigma_H: the outer half of the leading wing within 10 degrees of it, that wing
    reaching at least 3 a0 (the other may arrest: both share one pressure, and the shorter one's K
    falls behind);
  - the split holds: crack volume within 5 % of the fluid held after breakdown (median), mass balance
    1e-9, energy balance 5e-2 (the path tests' tolerances).
The three stress ratios (a larger difference turns sooner) and the mesh scatter: benchmarks/turning_kgd.py."""
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "support"))
sys.path.insert(0, os.path.join(here, "..", "..", "tools", "python"))
from checks import check, check_balances, failures, run_scene  # noqa: E402
from fracture_paths import inclined_notch_sif, mts_initiation, mts_kink, turning_summary  # noqa: E402

hydrofrac, input_dir = sys.argv[1], sys.argv[2]
SIGMA_H, SIGMA_h, BETA, A0 = 0.8e6, 0.5e6, 60.0, 0.1  # input/kgd_turning.yaml and .geo
K_IC = math.sqrt(10e9 / (1 - 0.25 ** 2) * 2.81)  # the band's rock: sqrt(E' G)

# The closed forms first: pure mode II kinks by -70.5 deg (Erdogan and Sih 1963), and at the criterion's
# initiation pressure its equivalent K is K_Ic.
pure_shear = math.degrees(mts_kink(0.0, 1.0))
check(abs(pure_shear + 70.53) < 0.01, f"maximum-tangential-stress kink in pure mode II: {pure_shear:.3f} deg (-70.53)")
initiation, kink = mts_initiation(SIGMA_H, SIGMA_h, BETA, A0, K_IC)
k_one, k_two = inclined_notch_sif(initiation, SIGMA_H, SIGMA_h, BETA, A0)
equivalent = k_one * math.cos(kink / 2) ** 3 - 1.5 * k_two * math.cos(kink / 2) * math.sin(kink)
check(abs(equivalent / K_IC - 1) < 1e-9, f"at the initiation pressure {initiation / 1e6:.4f} MPa the equivalent K is "
      f"{equivalent / K_IC:.12f} K_Ic (1e-9)")

out, rows, col = run_scene(hydrofrac, os.path.join(input_dir, "kgd_turning.yaml"), prefix="hydrofrac_turning_",
                           tail=600)
row = turning_summary(out, SIGMA_H, SIGMA_h, BETA, A0, K_IC, 0.3 * A0, (1.5 * A0, 2.5 * A0))
print(row)
check(col("time")[-1] >= 0.02 * (1 - 1e-9), f"the run completes: t = {col('time')[-1]:.4f} s")
check(abs(row["kink_err_deg"]) <= 10.0,
      f"kink: wings {row['wing_a_kink_dir_deg']:.1f} and {row['wing_b_kink_dir_deg']:.1f} deg, mean "
      f"{row['kink_dir_mean_deg']:.1f}, against the maximum-tangential-stress {row['mts_direction_deg']:.1f} deg at "
      f"its initiation pressure {row['mts_initiation_Pa'] / 1e6:.3f} MPa: {row['kink_err_deg']:+.1f} deg (tolerance 10; "
      f"the run first breaks at {row['first_break_pressure_Pa'] / 1e6:.3f} MPa, where the criterion says "
      f"{row['mts_direction_at_first_break_deg']:.1f} deg)")
check(0.0 <= row["turned_dir_deg"] < row["mts_direction_deg"],
      f"turning on: {row['turned_dir_deg']:.1f} deg at 1.5-2.5 a0, between sigma_H's 0 and the kink's "
      f"{row['mts_direction_deg']:.1f} deg")
check(abs(row["lead_final_dir_deg"]) <= 10.0 and row["lead_reach_m"] >= 3 * A0,
      f"parallel to sigma_H: the leading wing's outer half at {row['lead_final_dir_deg']:+.1f} deg (tolerance 10), "
      f"reaching {row['lead_reach_m']:.3f} m from its tip (>= 3 a0); the other reaches "
      f"{min(row['wing_a_reach_m'], row['wing_b_reach_m']):.3f} m")
check(row["mismatch_median_pct"] < 5.0,
      f"crack volume against the fluid held after breakdown, median {row['mismatch_median_pct']:.2f} % (tolerance 5 %); "
      f"worst {row['mismatch_worst_pct']:.1f} %; step-to-step pressure change {row['swing_median_pct']:.2f} % (median)")
check_balances(rows, col)
sys.exit(1 if failures else 0)
