#!/usr/bin/env python3
"""Per particle frame of a `pcrit simulate --vtk-every N` run: the cytoplasm against the tip, pressures by phase.

Usage: vtp_frames_census.py DIR [TIP_UM=24] [NECK_UM=0.8] [DP_PA]   (standard library only)

Reads DIR/particles.pvd and each frame it lists (the cell's particles are unwrapped near its centre, as
bench/vtp_neck_census.py explains). Prints one line per frame: t [s], cytoplasm particles upstream of /
in / downstream of the neck (tip ± NECK), their mean pressure, and the membrane and plasma pressure ranges [Pa].
Given DP_PA (the run's ΔP = ρ g L), also the drop of the reduced pressure p − ρ g x across the cell, from the
plasma within 4 µm of its rear to that within 4 µm of its front: the body force on every particle is the same
as a drop ΔP of the reduced pressure across the periodic unit, so a cell that seals the pore holds all of ΔP
as a reduced-pressure drop, and a leak past it holds less (docs/model.md, "SPH fluid").
"""
import os
import statistics
import sys
import xml.etree.ElementTree as ET

from vtp_neck_census import cytoplasm_census, plasma_beside_cell, read_frame

PERIOD_UM = 24.0  # l1 + l2 + l3 of the default scene
d = sys.argv[1]
given = [float(a) for a in sys.argv[2:4]]
tip, neck = given + [24.0, 0.8][len(given):]
dp = float(sys.argv[4]) if len(sys.argv) > 4 else None
for ds in ET.parse(os.path.join(d, "particles.pvd")).getroot().iter("DataSet"):
    t = float(ds.get("timestep"))
    try:
        phase, p, x = read_frame(os.path.join(d, ds.get("file")))
    except ET.ParseError:  # a frame cut short by an interrupted run
        continue
    groups = cytoplasm_census(x, p, phase, tip, neck)
    cyt = [c for g in groups.values() for c in g]
    mem = [pi for pi, ph in zip(p, phase) if ph == 2]
    plasma = [pi for pi, ph in zip(p, phase) if ph == 0]
    reduced = ""
    if dp is not None:
        up, down = plasma_beside_cell(x, x, p, phase, PERIOD_UM)
        if up and down:
            g = dp / PERIOD_UM  # ρ g [Pa/µm]
            drop = statistics.mean(q - g * xi for xi, q in up) - statistics.mean(q - g * xi for xi, q in down)
            reduced = f"  reduced-p drop {drop:5.2f} Pa = {drop / dp:.2f} ΔP"
    print(f"t={t:.4f} cyt up/neck/down {len(groups['upstream'])}/{len(groups['neck'])}/{len(groups['downstream'])}  "
          f"p_cyt mean {statistics.mean(pi for _, pi in cyt):6.2f}  "
          f"p_mem min/mean/max {min(mem):7.2f}/{statistics.mean(mem):6.2f}/{max(mem):7.2f}  "
          f"p_plasma min/max {min(plasma):6.2f}/{max(plasma):6.2f}{reduced}")
