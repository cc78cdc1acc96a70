#!/usr/bin/env python3
"""Per particle frame of a `pcrit simulate --vtk-every N` run: where the cytoplasm sits against the tip, and
the pressures by phase (session 27).

Usage: vtp_frames_census.py DIR [TIP_UM=24] [NECK_UM=0.8]   (standard library only)

Reads DIR/particles.pvd and each frame it lists (the cell's particles are unwrapped near its centre, as
bench/vtp_neck_census.py explains). Prints one line per frame: t [s], cytoplasm particles upstream of /
in / downstream of the neck (tip ± NECK), their mean pressure, and the membrane and plasma pressure ranges [Pa].
"""
import os
import statistics
import sys
import xml.etree.ElementTree as ET

from vtp_neck_census import cytoplasm_census, read_frame

d = sys.argv[1]
given = [float(a) for a in sys.argv[2:4]]
tip, neck = given + [24.0, 0.8][len(given):]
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
    print(f"t={t:.4f} cyt up/neck/down {len(groups['upstream'])}/{len(groups['neck'])}/{len(groups['downstream'])}  "
          f"p_cyt mean {statistics.mean(pi for _, pi in cyt):6.2f}  "
          f"p_mem min/mean/max {min(mem):7.2f}/{statistics.mean(mem):6.2f}/{max(mem):7.2f}  "
          f"p_plasma min/max {min(plasma):6.2f}/{max(plasma):6.2f}")
