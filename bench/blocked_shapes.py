#!/usr/bin/env python3
"""A blocked coupled cell against static equilibria of the same mesh at the same ΔP.

Usage: bench/blocked_shapes.py RUN_DIR STATIC.vtp [STATIC.vtp …] [--dp-pa P] [--seal-um X]
  RUN_DIR: a `pcrit simulate --out RUN_DIR --vtk-every N` directory (its last membrane_*.vtp and
  the last --frames particles_*.vtp are read); STATIC.vtp: `pcrit quasi-static --vtk` shapes (the same scene and turn).

Prints, for each shape, front, rear, length, half-width, thickness, area and volume, and the
displacement of the coupled cell's vertices from each static shape's (same vertex numbering), split
into the rear half and the front half of the cell. From the coupled run's particles: the plasma's
pressure upstream of the cell, in the cell's side gaps and downstream, the cytoplasm's, and the
plasma's flow past the cell through the narrowest section (the leak).
"""
import argparse
import glob
import json
import math
import os
import re
import xml.etree.ElementTree as ET


def read_vtp(path):
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    pts = [float(v) for v in piece.find("Points/DataArray").text.split()]
    points = [tuple(pts[i:i + 3]) for i in range(0, len(pts), 3)]
    data = {}
    for arr in piece.find("PointData") or []:
        vals = [float(v) for v in arr.text.split()]
        k = int(arr.get("NumberOfComponents", "1"))
        data[arr.get("Name")] = vals if k == 1 else [tuple(vals[i:i + k]) for i in range(0, len(vals), k)]
    tris = []
    polys = piece.find("Polys")
    if polys is not None:
        conn = [int(v) for v in polys.find("DataArray[@Name='connectivity']").text.split()]
        tris = [tuple(conn[i:i + 3]) for i in range(0, len(conn), 3)]
    return points, tris, data


def last_frames(run_dir, stem, k=1):
    frames = glob.glob(os.path.join(run_dir, stem + "_*.vtp"))
    return sorted(frames, key=lambda f: int(re.search(r"_(\d+)\.vtp$", f).group(1)))[-k:]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def area_volume(points, tris):
    area = volume = 0.0
    for i, j, k in tris:
        a, b, c = points[i], points[j], points[k]
        n = cross(sub(b, a), sub(c, a))
        area += 0.5 * math.sqrt(sum(v * v for v in n))
        volume += sum(a[m] * cross(b, c)[m] for m in range(3)) / 6.0
    return area, abs(volume)


def describe(name, points, tris):
    um = 1e6
    xs, ys, zs = [p[0] for p in points], [p[1] for p in points], [p[2] for p in points]
    area, volume = area_volume(points, tris)
    print(f"{name:34s} front {max(xs) * um:6.2f}  rear {min(xs) * um:6.2f}  length {(max(xs) - min(xs)) * um:5.2f}"
          f"  half-width {max(abs(y) for y in ys) * um:4.2f}  thickness {(max(zs) - min(zs)) * um:4.2f} µm"
          f"  area {area * um * um:6.2f} µm²  volume {volume * um ** 3:6.2f} µm³")


def compare(coupled, static, name):
    um = 1e6
    mid = 0.5 * (min(p[0] for p in coupled) + max(p[0] for p in coupled))
    for half, keep in (("rear half", lambda p: p[0] < mid), ("front half", lambda p: p[0] >= mid)):
        d = [sub(c, s) for c, s in zip(coupled, static) if keep(c)]
        n = len(d)
        mean = [sum(v[m] for v in d) / n * um for m in range(3)]
        rms = math.sqrt(sum(sum(x * x for x in v) for v in d) / n) * um
        print(f"  coupled − {name}, {half} ({n} vertices): mean (dx, dy, dz) = "
              f"({mean[0]:+.2f}, {mean[1]:+.2f}, {mean[2]:+.2f}) µm, rms {rms:.2f} µm")


def pressures(particle_paths, membrane, dp_pa, seal_um, period_um):
    """The fluid at rest under the body force ρg = ΔP/L has p rising by ΔP/L along the flow, in the
    plasma (from just past the seal, through the periodic end, to the cell's rear and along its
    sides) and in the cytoplasm alike; the deviations from that line are what the load on the
    membrane differs by from the static model's step."""
    points, phase, p, vel = [], [], [], []
    for path in particle_paths:  # pooled over the frames: the gaps hold a few particles each
        pts, _, data = read_vtp(path)
        points += pts
        phase += data["phase (0 plasma, 1 cytoplasm, 2 membrane)"]
        p += data["pressure_pa"]
        vel += data["velocity_m_per_s"]
    um = 1e6
    rear = min(q[0] for q in membrane) * um
    front = max(q[0] for q in membrane) * um
    slope = dp_pa / period_um
    # Path coordinate of the plasma from the seal's downstream side: s in [0, L).
    s_of = lambda x: (x - seal_um) % period_um
    plasma = [i for i in range(len(points)) if phase[i] == 0]
    s_rear = s_of(rear)
    free = [i for i in plasma if 1.0 < s_of(points[i][0] * um) < s_rear - 1.0]
    p0 = sum(p[i] - slope * s_of(points[i][0] * um) for i in free) / len(free)
    print(f"plasma at rest: p = p0 + (ΔP/L) s, s the path from the seal; p0 from the {len(free)} particle-frames "
          f"between s = 1 µm and the rear less 1 µm ({len(particle_paths)} frames). Deviations in units of ΔP = {dp_pa} Pa:")
    bins = {}
    for i in plasma:
        sx = s_of(points[i][0] * um)
        bins.setdefault(int(sx), []).append(p[i] - p0 - slope * sx)
    for b in sorted(bins):
        v = bins[b]
        where = "beside the cell" if b + 1 > s_rear else ("past the front" if b < (front - seal_um) % period_um + 1 else "")
        print(f"  s {b:2d}–{b + 1:2d} µm (x {((seal_um + b) % period_um):5.1f}): {sum(v) / len(v) / dp_pa:+.3f}"
              f"  ({len(v)} particles) {where}")
    cyto = [i for i in range(len(points)) if phase[i] == 1]
    pc = [p[i] - slope * (points[i][0] * um - seal_um) for i in cyto]
    pc_mean = sum(pc) / len(pc)
    print(f"  cytoplasm, less the same slope, at the seal: p0 {(pc_mean - p0) / dp_pa:+.3f} ΔP "
          f"(sd {math.sqrt(sum((v - pc_mean) ** 2 for v in pc) / len(pc)) / dp_pa:.3f}, {len(pc)} particles): "
          f"transmembrane load upstream {(p0 + dp_pa - pc_mean) / dp_pa:+.3f} ΔP, downstream {(p0 - pc_mean) / dp_pa:+.3f} ΔP")
    near = [i for i in plasma if abs(points[i][0] * um - seal_um) < 0.75]
    u = [vel[i][0] for i in near]
    if u:
        print(f"  plasma within 0.75 µm of the seal: {len(u)} particles, mean u_x {sum(u) / len(u) * um:+.2f} µm/s, "
              f"largest {max(u, key=abs) * um:+.2f} µm/s")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("static", nargs="+")
    ap.add_argument("--dp-pa", type=float, default=None, help="ΔP of the run (default: the run's summary.json)")
    ap.add_argument("--seal-um", type=float, default=23.0, help="x of the seal [µm] (default: the tip's neck, 23)")
    ap.add_argument("--frames", type=int, default=1, help="particle frames pooled, the last ones [1]")
    ap.add_argument("--period-um", type=float, default=24.0, help="the periodic unit's length L [µm]")
    a = ap.parse_args()
    membrane_path = last_frames(a.run_dir, "membrane")[0]
    coupled, tris, _ = read_vtp(membrane_path)
    describe("coupled (" + os.path.basename(membrane_path) + ")", coupled, tris)
    statics = []
    for path in a.static:
        pts, t, _ = read_vtp(path)
        describe("static (" + os.path.basename(path) + ")", pts, t or tris)
        statics.append((os.path.basename(path), pts))
    for name, pts in statics:
        if len(pts) == len(coupled):
            compare(coupled, pts, name)
    dp = a.dp_pa
    if dp is None:
        summary = json.load(open(os.path.join(a.run_dir, "summary.json")))
        dp = summary.get("summary", summary)["dp_pa"]
    pressures(last_frames(a.run_dir, "particles", a.frames), coupled, dp, a.seal_um, a.period_um)


if __name__ == "__main__":
    main()
