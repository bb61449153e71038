"""Where a free fracture went: the broken crack elements of a run's last frame, split into the two wings
of a notch, measured against the notch tips (the kink at initiation, the direction it settles in, the
distance it takes to turn), and the closed forms they are compared with: the stress intensity factors
of a pressurised inclined crack under in-situ stress and the maximum-tangential-stress kink angle of
Erdogan and Sih (1963); and the fractures of two clusters on a wellbore, for the stress shadow. Used by
benchmarks/turning_kgd.py, benchmarks/shale_free_shadow.py and their tests."""
import math
import os

import h5py
import numpy as np


def inclined_notch_sif(pressure, sigma_H, sigma_h, beta_deg, half_length):
    """K_I, K_II (Pa m^0.5) at the tips of a straight crack of half-length a at beta from sigma_H (its
    direction the x axis; compression positive), loaded inside by a uniform fluid pressure, in an infinite
    plate: K_I = (p - sigma_n) sqrt(pi a), K_II = tau sqrt(pi a), sigma_n = sigma_H sin^2 beta + sigma_h
    cos^2 beta, tau = (sigma_H - sigma_h) sin beta cos beta (Tada, Paris and Irwin 2000). K_II > 0 turns
    the tip at +beta toward the x axis."""
    b = math.radians(beta_deg)
    sigma_n = sigma_H * math.sin(b) ** 2 + sigma_h * math.cos(b) ** 2
    tau = (sigma_H - sigma_h) * math.sin(b) * math.cos(b)
    root = math.sqrt(math.pi * half_length)
    return (pressure - sigma_n) * root, tau * root


def mts_kink(k_one, k_two):
    """The kink angle (radians) of the maximum-tangential-stress criterion (Erdogan and Sih 1963):
    K_I sin(theta) + K_II (3 cos(theta) - 1) = 0, the root with the largest hoop stress; negative for
    K_II > 0 (measured from the crack's own direction, counter-clockwise positive)."""
    if k_two == 0.0:
        return 0.0
    return 2.0 * math.atan((k_one - math.sqrt(k_one * k_one + 8.0 * k_two * k_two)) / (4.0 * k_two))


def mts_initiation(sigma_H, sigma_h, beta_deg, half_length, k_ic):
    """The fluid pressure at which the notch starts to grow by the maximum-tangential-stress criterion,
    K_I cos^3(theta/2) - 3/2 K_II cos(theta/2) sin(theta) = K_Ic at the kink angle theta (Erdogan and Sih
    1963), found by bisection from the normal stress on the notch (K_I = 0) up; with the kink angle."""
    def excess(pressure):
        k_one, k_two = inclined_notch_sif(pressure, sigma_H, sigma_h, beta_deg, half_length)
        theta = mts_kink(k_one, k_two)
        half = 0.5 * theta
        return k_one * math.cos(half) ** 3 - 1.5 * k_two * math.cos(half) * math.sin(theta) - k_ic
    b = math.radians(beta_deg)
    low = sigma_H * math.sin(b) ** 2 + sigma_h * math.cos(b) ** 2
    high = low + 2.0 * k_ic / math.sqrt(math.pi * half_length)
    for _ in range(200):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if excess(middle) < 0.0 else (low, middle)
    pressure = 0.5 * (low + high)
    return pressure, mts_kink(*inclined_notch_sif(pressure, sigma_H, sigma_h, beta_deg, half_length))


def renshaw_pollard_friction(sigma_H, sigma_h, t0):
    """The critical friction of the Renshaw and Pollard (1995) criterion at 90 degrees: with compressions
    as magnitudes, sigma_H normal to the interface and sigma_h along it, the fracture crosses when
    sigma_H / (T0 + sigma_h) > (0.35 + 0.35 / mu) / 1.06, i.e. when mu exceeds the value returned (inf
    where no friction lets it cross)."""
    excess = 1.06 * sigma_H / (t0 + sigma_h) - 0.35
    return 0.35 / excess if excess > 0 else math.inf


def wall_edge_breakdown(xy, cracks, radius, tensile_strength, sigma_x, sigma_y):
    """The cavity pressure at which the best-placed crack element at a borehole wall opens, in the Kirsch
    field (compressions as magnitudes, sigma_x along x): a wall edge at azimuth phi whose direction is
    theta off the radial carries, at pressure p, the hoop tension (p - A) cos^2 theta less the radial
    compression p sin^2 theta, A = sigma_x + sigma_y - 2 (sigma_x - sigma_y) cos 2 phi, so it reaches
    the tensile strength at p = (T + A cos^2 theta) / cos 2 theta: 3 sigma_y - sigma_x + T (Hubbert and
    Willis 1957) for a radial edge on the x axis, more for any other. Returns that pressure with the
    edge's theta and phi (degrees)."""
    a, b = xy[cracks[:, 0]], xy[cracks[:, 1]]
    ra, rb = np.hypot(*a.T), np.hypot(*b.T)
    on_wall = 1e-6 * radius
    wall = (np.minimum(ra, rb) < radius + on_wall) & (np.maximum(ra, rb) > radius + on_wall)
    edge, mid = (b - a)[wall], 0.5 * (a + b)[wall]
    radial = mid / np.hypot(*mid.T)[:, None]
    theta = np.arccos(np.clip(np.abs(np.sum(edge * radial, axis=1)) / np.hypot(*edge.T), 0.0, 1.0))
    phi = np.arctan2(mid[:, 1], mid[:, 0])
    hoop_compression = sigma_x + sigma_y - 2 * (sigma_x - sigma_y) * np.cos(2 * phi)
    opens = np.cos(2 * theta) > 0  # steeper edges stay under compression
    pressure = np.full(theta.shape, np.inf)
    cos_theta, cos_2theta = np.cos(theta[opens]), np.cos(2 * theta[opens])
    pressure[opens] = (tensile_strength + hoop_compression[opens] * cos_theta ** 2) / cos_2theta
    best = int(np.argmin(pressure))
    return float(pressure[best]), math.degrees(theta[best]), math.degrees(phi[best])


def last_frame(fields):
    """The latest frame group of an open fields.h5."""
    return fields[max((k for k in fields if k.startswith("frame")), key=lambda k: fields[k].attrs["time"][0])]


def last_frame_broken(out):
    """Midpoints and lengths of the crack elements broken in the last frame that were not pre-existing."""
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        xy, cracks, pre = f["mesh/xy"][:], f["mesh/cracks"][:], f["mesh/crack_preexisting"][:]
        broken = (last_frame(f)["crack_state"][:] == 2) & (pre == 0)
    a, b = xy[cracks[broken, 0]], xy[cracks[broken, 1]]
    return 0.5 * (a + b), np.hypot(*(b - a).T)


def wings(out, beta_deg, half_length):
    """Per wing (+1: the tip at +beta, -1: the other), the broken elements beyond that tip as
    (distances from the tip, positions relative to the tip turned by 180 degrees for the -1 wing, so that
    both wings read as the +1 one, lengths); the wing a point belongs to is the side of the notch's normal
    plane through the well."""
    mid, length = last_frame_broken(out)
    axis = np.array([math.cos(math.radians(beta_deg)), math.sin(math.radians(beta_deg))])
    result = {}
    for sign in (1, -1):
        side = sign * (mid @ axis) > 0
        rel = sign * mid[side] - half_length * axis
        result[sign] = (np.hypot(*rel.T), rel, length[side])
    return result


def direction(rel, length):
    """Direction (degrees from the x axis, in (-90, 90]) of the length-weighted principal axis."""
    if len(length) < 2:
        return math.nan
    values, vectors = np.linalg.eigh(np.cov(rel.T, aweights=length))
    axis = vectors[:, np.argmax(values)]
    return (math.degrees(math.atan2(axis[1], axis[0])) + 90.0) % 180.0 - 90.0


def chord_direction(rel, length):
    """Direction (degrees from the x axis) from the tip to the length-weighted centre of the elements."""
    centre = np.average(rel, axis=0, weights=length)
    return math.degrees(math.atan2(centre[1], centre[0]))


def wing_measures(wing, kink_radius, turn_band, final_share=0.5):
    """The kink (direction from the tip to the centre of the elements within kink_radius of it), the
    direction turned to by turn_band (from the tip to the centre of the elements at distances between
    its two ends: a smaller angle at the same distance is a path that turned sooner), the final
    direction (principal axis of the outer final_share of the wing) and the wing's reach; nan where the
    wing has no element there."""
    r, rel, length = wing
    if len(r) == 0:
        return {"reach": 0.0, "kink_dir": math.nan, "turned_dir": math.nan, "final_dir": math.nan}
    reach = float(r.max())

    def chord(select):
        return chord_direction(rel[select], length[select]) if select.sum() >= 2 else math.nan
    outer = r >= (1.0 - final_share) * reach
    return {"reach": reach, "kink_dir": chord(r <= kink_radius),
            "turned_dir": chord((r >= turn_band[0]) & (r <= turn_band[1])),
            "final_dir": direction(rel[outer], length[outer])}


def series_columns(out):
    """A reader of the run's series.csv: col("time") -> numpy array."""
    import csv
    rows = list(csv.DictReader(open(os.path.join(out, "series.csv"))))
    return lambda name: np.array([float(r[name]) for r in rows])


def turning_summary(out, sigma_H, sigma_h, beta_deg, half_length, k_ic, kink_radius, turn_band):
    """The turning measures of a run of input/kgd_turning.yaml (or a variant). The kink of each wing and
    their mean against the maximum-tangential-stress angle at the criterion's own initiation pressure
    (reported also at the pressure of the run's first break beyond the notch, which the cohesive zone
    puts higher); the direction turned to by turn_band, averaged over the wings that reach it; the final
    direction of the leading wing (with one pressure in both, the shorter wing's K falls behind and it
    may arrest); the split's figures after breakdown."""
    col = series_columns(out)
    t, p = col("time"), col("injection_pressure")
    first = first_break(col)
    initiation, kink = mts_initiation(sigma_H, sigma_h, beta_deg, half_length, k_ic)
    predicted = beta_deg + math.degrees(kink)
    k_one, k_two = inclined_notch_sif(p[first], sigma_H, sigma_h, beta_deg, half_length)
    row = {"mts_initiation_Pa": round(initiation), "mts_direction_deg": round(predicted, 1),
           "first_break_s": round(float(t[first]), 5), "first_break_pressure_Pa": round(float(p[first])),
           "mts_direction_at_first_break_deg": round(beta_deg + math.degrees(mts_kink(k_one, k_two)), 1)}
    measures = [wing_measures(w, kink_radius, turn_band) for w in wings(out, beta_deg, half_length).values()]
    for m, name in zip(measures, ("wing_a", "wing_b")):
        for key in ("kink_dir", "turned_dir", "final_dir", "reach"):
            row[f"{name}_{key}{'_m' if key == 'reach' else '_deg'}"] = round(m[key], 3 if key == "reach" else 1)
    row["kink_dir_mean_deg"] = round(float(np.mean([m["kink_dir"] for m in measures])), 1)
    row["kink_err_deg"] = round(row["kink_dir_mean_deg"] - predicted, 1)
    turned = [m["turned_dir"] for m in measures if not math.isnan(m["turned_dir"])]
    row["turned_dir_deg"] = round(float(np.mean(turned)), 1) if turned else math.nan
    lead = max(measures, key=lambda m: m["reach"])
    row["lead_final_dir_deg"] = round(lead["final_dir"], 1)
    row["lead_reach_m"] = round(lead["reach"], 3)
    row.update(split_figures(col, first))  # breakdown: the confinement's early pressure peak opens only the notch
    return row


def first_break(col):
    """The series row of the run's first broken element (0 if none broke)."""
    return int(np.argmax(col("broken_count") > 0))


def split_figures(col, breakdown):
    """The coupled split after the series row `breakdown`: step-to-step pressure change and crack volume
    against the fluid the fractures hold (median, worst, %), and the worst mass and energy balances."""
    p, after = col("injection_pressure"), slice(breakdown + 1, None)
    mismatch = np.abs(col("crack_volume") - col("crack_volume")[0] - col("fracture_volume")) / np.maximum(
        col("fracture_volume"), 1e-300)
    return {"swing_median_pct": round(100 * float(np.median(np.abs(np.diff(p[after])) / p[after][1:])), 2),
            "mismatch_median_pct": round(100 * float(np.median(mismatch[after])), 2),
            "mismatch_worst_pct": round(100 * float(np.max(mismatch[after])), 2),
            "mass_balance": float(np.max(np.abs(col("mass_balance_error")))),
            "energy_balance": float(np.max(np.abs(col("energy_balance_error"))))}


def crossing_measures(out, distance, beta_deg, meeting_radius, residual_aperture):
    """Per wing (+1: x > 0, -1: x < 0) of a run of input/kgd_crossing.yaml (or a variant), with the joint
    through (wing * distance, 0) at beta_deg to the x axis (mirrored for the wing at x < 0): how near the
    fracture came to the joint (the largest distance of a broken rock element on the well's side, counted
    along x), how far past the joint line it broke (the largest signed distance, normal to the joint, of a
    broken rock element beyond it), crossed when that exceeds meeting_radius (it left the refined meeting
    zone, where the joint's own stress concentration may break a few elements); the fracture's largest
    opening within meeting_radius of the joint, and the joint's response: its elements' largest slip, and
    the length of it open (aperture above twice the residual) and wet (fluid pressure on it)."""
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        xy, cracks, pre = f["mesh/xy"][:], f["mesh/cracks"][:], f["mesh/crack_preexisting"][:]
        frame = last_frame(f)
        state, slip, opening = frame["crack_state"][:], frame["crack_slip"][:], frame["crack_opening"][:]
        aperture, pressure = frame["crack_aperture"][:], frame["fracture_pressure"][:]
    a, b = xy[cracks[:, 0]], xy[cracks[:, 1]]
    mid, length = 0.5 * (a + b), np.hypot(*(b - a).T)
    beta = math.radians(beta_deg)
    normal = np.array([math.sin(beta), -math.cos(beta)])  # of the joint at x > 0, pointing away from the well
    rock = (state == 2) & (pre == 0)
    result = {}
    for wing in (1, -1):
        anchor = np.array([wing * distance, 0.0])
        n = np.array([wing * normal[0], normal[1]])  # the joints are mirror images about x = 0
        past = (mid - anchor) @ n
        side = wing * mid[:, 0] > 0
        near, far = rock & side & (past < 0), rock & side & (past > 0)
        at_joint = near & (past > -meeting_radius)
        on_joint = (pre == 1) & (np.abs(past) < 1e-6 * distance + 1e-9) & side
        row = {"approach_m": float(np.max(wing * mid[near, 0])) if near.any() else 0.0,
               "beyond_m": float(np.max(past[far])) if far.any() else 0.0,
               "opening_at_joint_m": float(opening[at_joint].max()) if at_joint.any() else 0.0,
               "joint_slip_max_m": float(np.abs(slip[on_joint]).max()) if on_joint.any() else 0.0,
               "joint_open_m": float(length[on_joint & (aperture > 2 * residual_aperture)].sum()),
               "joint_wet_m": float(length[on_joint & (pressure > 0)].sum())}
        row["crossed"] = row["beyond_m"] > meeting_radius
        result[wing] = row
    return result


def crossing_outcome(out, beta_deg, distance=0.25, meeting_radius=0.04, residual_aperture=1e-7, band_h=0.01):
    """crossing_measures of a run of input/kgd_crossing.yaml (its joints at +-distance, meeting zones of
    meeting_radius, band elements of band_h) as one flat row: per wing whether it reached its joint
    (broken rock within band_h of the joint line), what it did there, and the run's outcome: "crossed"
    if a wing that reached crossed, "arrested" if wings reached and none crossed, else "not reached"."""
    measures = crossing_measures(out, distance, beta_deg, meeting_radius, residual_aperture)
    row, reached_any, crossed_any = {}, False, False
    for wing, name in ((1, "right"), (-1, "left")):
        m = measures[wing]
        reached = m["approach_m"] >= distance - band_h or m["beyond_m"] > 0
        reached_any |= reached
        crossed_any |= reached and m["crossed"]
        row[f"{name}_reached"] = reached
        row[f"{name}_beyond_m"] = round(m["beyond_m"], 3)
        row[f"{name}_opening_at_joint_m"] = float(f"{m['opening_at_joint_m']:.2e}")
        row[f"{name}_joint_slip_max_m"] = float(f"{m['joint_slip_max_m']:.2e}")
        row[f"{name}_joint_wet_m"] = round(m["joint_wet_m"], 3)
        row[f"{name}_joint_open_m"] = round(m["joint_open_m"], 3)
    row["outcome"] = "crossed" if crossed_any else "arrested" if reached_any else "not reached"
    return row


def cluster_fracture_shape(mid, length, cluster_x, away, notch):
    """(reach past the notch m, tip x offset m, lean deg) of one fracture's broken elements (midpoints, lengths)
    from a cluster at x = cluster_x on the wellbore y = 0; away = +1 where 'away from the other cluster' is +x,
    -1 where it is -x."""
    if len(mid) == 0:
        return 0.0, 0.0, 0.0
    tip = mid[np.argmax(mid[:, 1])]
    centre = np.average(mid, axis=0, weights=length)
    values, vectors = np.linalg.eigh(np.cov((mid - centre).T, aweights=length) if len(mid) > 1 else np.eye(2))
    axis = vectors[:, np.argmax(values)] * (1 if vectors[1, np.argmax(values)] >= 0 else -1)
    return float(tip[1] - notch), float(away * (tip[0] - cluster_x)), math.degrees(math.atan2(away * axis[0], axis[1]))


def cluster_fractures(out, inner_x, outer_x, notch):
    """Two clusters on the wellbore y = 0 (inner_x < outer_x), fractures growing along y from notches of
    length notch: per frame time, {inner|outer: cluster_fracture_shape}, a broken element (not broken at
    the start: notches, natural fractures) belonging to the cluster nearer in x."""
    result = {}
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        xy, cracks = f["mesh/xy"][:], f["mesh/cracks"][:]
        mid = 0.5 * (xy[cracks[:, 0]] + xy[cracks[:, 1]])
        length = np.hypot(*(xy[cracks[:, 1]] - xy[cracks[:, 0]]).T)
        nearer_inner = np.abs(mid[:, 0] - inner_x) < np.abs(mid[:, 0] - outer_x)
        names = sorted(k for k in f if k.startswith("frame_"))
        at_start = f[names[0]]["crack_state"][:] == 2  # the notches and the natural fracture
        for name in names:
            broken = (f[name]["crack_state"][:] == 2) & ~at_start & (mid[:, 1] > 0.5 * notch)
            time_s = float(f[name].attrs["time"][0])
            result[round(time_s, 3)] = {
                "inner": cluster_fracture_shape(mid[broken & nearer_inner], length[broken & nearer_inner], inner_x, -1, notch),
                "outer": cluster_fracture_shape(mid[broken & ~nearer_inner], length[broken & ~nearer_inner], outer_x, 1, notch)}
    return result
