"""Grains of a run and how it cracked them: from fields.h5 (mesh/grain, mesh/material, the last frame's
crack_state), the crack elements inside a grain (intragranular) and between two (intergranular), by
mineral pair, their length and the broken length; and what the mesh made of the grains (elements across
each, whether each boundary between two grains is one straight line). Used by benchmarks/granite_grains.py
and tests/verification/granite_grains.py."""
import collections
import os

import h5py
import numpy as np


def _read(out):
    with h5py.File(os.path.join(out, "fields.h5"), "r") as f:
        mesh = {k: f["mesh"][k][:] for k in ("triangles", "xy", "material", "cracks")}
        mesh["grain"] = f["mesh/grain"][:] if "grain" in f["mesh"] else None
        frames = sorted(k for k in f if k.startswith("frame"))
        mesh["states"] = [f[k]["crack_state"][:] for k in frames]
        mesh["times"] = [float(f[k].attrs["time"]) if "time" in f[k].attrs else float("nan") for k in frames]
    return mesh


def crack_sides(triangles, xy, cracks):
    """The two triangles on each crack element, matched by the coordinates of its ends."""
    key = lambda p: (round(p[0] * 1e9), round(p[1] * 1e9))
    edge_triangles = collections.defaultdict(list)
    for t, corners in enumerate(triangles):
        for a, b in ((0, 1), (1, 2), (2, 0)):
            edge_triangles[frozenset((key(xy[corners[a]]), key(xy[corners[b]])))].append(t)
    sides = np.array([edge_triangles[frozenset((key(xy[a]), key(xy[b])))] for a, b in cracks])
    assert sides.ndim == 2 and sides.shape[1] == 2, "every crack element has two triangles"
    return sides


def mineral_names(material, area, minerals, fractions):
    """Material index -> mineral name, matched by area share (the mineral fractions differ)."""
    shares = {m: float(np.sum(area[material == m]) / np.sum(area)) for m in np.unique(material)}
    by_share = sorted(shares, key=shares.get)
    names = [n for _, n in sorted(zip(fractions, minerals))]
    return dict(zip(by_share, names)), shares


def triangle_areas(triangles, xy):
    c = xy[triangles]
    return 0.5 * np.abs((c[:, 1, 0] - c[:, 0, 0]) * (c[:, 2, 1] - c[:, 0, 1]) -
                        (c[:, 2, 0] - c[:, 0, 0]) * (c[:, 1, 1] - c[:, 0, 1]))


def grain_mesh_measures(mesh, sides):
    """Elements across each grain (its equivalent diameter over the mean length of its elements' edges)
    and the boundaries between two grains that are one straight line (every crack element on it within
    1e-9 of the boundary's length of the line through its two farthest ends)."""
    tri, xy, grain = mesh["triangles"], mesh["xy"], mesh["grain"]
    area = triangle_areas(tri, xy)
    edge = np.stack([np.linalg.norm(xy[tri[:, (k + 1) % 3]] - xy[tri[:, k]], axis=1) for k in range(3)], 1).mean(1)
    across = []
    for g in np.unique(grain[grain >= 0]):
        inside = grain == g
        across.append(np.sqrt(4.0 * area[inside].sum() / np.pi) / edge[inside].mean())
    cracks = mesh["cracks"]
    ga, gb = grain[sides[:, 0]], grain[sides[:, 1]]
    boundaries = collections.defaultdict(list)
    for c in np.nonzero((ga != gb) & (ga >= 0) & (gb >= 0))[0]:
        boundaries[(min(ga[c], gb[c]), max(ga[c], gb[c]))].append(c)
    straight = 0
    for elements in boundaries.values():
        ends = xy[cracks[elements].ravel()]
        d = np.linalg.norm(ends[:, None, :] - ends[None, :, :], axis=2)
        i, j = np.unravel_index(np.argmax(d), d.shape)
        direction = (ends[j] - ends[i]) / d[i, j]
        offset = np.abs((ends[:, 0] - ends[i, 0]) * direction[1] - (ends[:, 1] - ends[i, 1]) * direction[0])
        straight += offset.max() <= 1e-9 * d[i, j]
    return np.array(across), straight, len(boundaries)


def cracking_by_contact(mesh, sides, names, state=None):
    """Length and broken length (state 2) of the crack elements by contact: ('biotite/quartz', 'inter')
    for two grains, ('quartz', 'intra') inside one. With `state` a given frame's crack_state."""
    xy, cracks, material, grain = mesh["xy"], mesh["cracks"], mesh["material"], mesh["grain"]
    state = mesh["states"][-1] if state is None else state
    length = np.linalg.norm(xy[cracks[:, 1]] - xy[cracks[:, 0]], axis=1)
    table = collections.defaultdict(lambda: [0.0, 0.0])
    for c in range(len(cracks)):
        ta, tb = sides[c]
        a, b = sorted((names[material[ta]], names[material[tb]]))
        intra = grain[ta] == grain[tb]
        key = (a, "intra") if intra else (f"{a}/{b}", "inter")
        table[key][0] += length[c]
        table[key][1] += length[c] * (state[c] == 2)
    return dict(table)


def summary(out, minerals, fractions):
    """Everything above for one run's output folder."""
    mesh = _read(out)
    sides = crack_sides(mesh["triangles"], mesh["xy"], mesh["cracks"])
    area = triangle_areas(mesh["triangles"], mesh["xy"])
    names, shares = mineral_names(mesh["material"], area, minerals, fractions)
    result = {"shares": {names[m]: s for m, s in shares.items()}, "mesh": mesh, "sides": sides, "names": names,
              "table": cracking_by_contact(mesh, sides, names)}
    if mesh["grain"] is not None:
        result["across"], result["straight"], result["boundaries"] = grain_mesh_measures(mesh, sides)
    return result


def inter_share(table):
    """Intergranular share of all crack-element length and of the broken length."""
    total = sum(v[0] for v in table.values())
    broken = sum(v[1] for v in table.values())
    inter_total = sum(v[0] for k, v in table.items() if k[1] == "inter")
    inter_broken = sum(v[1] for k, v in table.items() if k[1] == "inter")
    return inter_total / total, (inter_broken / broken if broken > 0 else float("nan")), broken
