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

d = sys.argv[1]
given = [float(a) for a in sys.argv[2:4]]
tip, neck = given + [24.0, 0.8][len(given):]
for ds in ET.parse(os.path.join(d, "particles.pvd")).getroot().iter("DataSet"):
    t = float(ds.get("timestep"))
    try:
        root = ET.parse(os.path.join(d, ds.get("file"))).getroot()
    except ET.ParseError:  # a frame cut short by an interrupted run
        continue
    arrays = {a.get("Name"): a for a in root.findall(".//PointData/DataArray")}
    phase = [int(float(v)) for v in next(a for n, a in arrays.items() if n.startswith("phase")).text.split()]
    p = [float(v) for v in arrays["pressure_pa"].text.split()]
    xyz = [float(v) * 1e6 for v in root.find(".//Points/DataArray").text.split()]
    x = [xyz[3 * i] for i in range(len(phase))]
    cyt = [(xi, pi) for xi, pi, ph in zip(x, p, phase) if ph == 1]
    mem = [pi for pi, ph in zip(p, phase) if ph == 2]
    plasma = [pi for pi, ph in zip(p, phase) if ph == 0]
    up = sum(1 for xi, _ in cyt if xi < tip - neck)
    down = sum(1 for xi, _ in cyt if xi > tip + neck)
    print(f"t={t:.4f} cyt up/neck/down {up}/{len(cyt) - up - down}/{down}  "
          f"p_cyt mean {statistics.mean(pi for _, pi in cyt):6.2f}  "
          f"p_mem min/mean/max {min(mem):7.2f}/{statistics.mean(mem):6.2f}/{max(mem):7.2f}  "
          f"p_plasma min/max {min(plasma):6.2f}/{max(plasma):6.2f}")
