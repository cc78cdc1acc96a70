#!/usr/bin/env python3
"""Where a cell's cytoplasm sits against the pore's tip in one particle frame of `pcrit simulate --vtk-every`.

Usage: vtp_neck_census.py particles_N.vtp [TIP_UM=24] [PERIOD_UM=24] [NECK_UM=0.8]   (standard library only)

The funnel unit is periodic in x (period l1 + l2 + l3). Frames written by older builds hold a cell
particle past the tip at x − period, so cell particles with x < period / 2 are taken as downstream
(x + period); current builds put the cell's particles at the image nearest its centre (unwrapped like
the membrane frame), and for a cell at the tip this rule then changes nothing. Prints the
cytoplasm particles upstream of the neck (x < tip − NECK), in it and downstream (x > tip + NECK),
with their mean pressures, and the plasma's mean pressure just upstream and downstream of the cell.
"""
import statistics
import sys
import xml.etree.ElementTree as ET


def read_frame(path):
    """(phase, pressure [Pa], x [µm]) of every particle of one particle frame."""
    root = ET.parse(path).getroot()
    arrays = {a.get("Name"): a for a in root.findall(".//PointData/DataArray")}
    phase = [int(float(v)) for v in next(a for n, a in arrays.items() if n.startswith("phase")).text.split()]
    pressure = [float(v) for v in arrays["pressure_pa"].text.split()]
    xyz = [float(v) * 1e6 for v in root.find(".//Points/DataArray").text.split()]
    return phase, pressure, [xyz[3 * i] for i in range(len(phase))]


def cytoplasm_census(x, pressure, phase, tip, neck):
    """The cytoplasm particles' (x, p) upstream of, in and downstream of the neck tip ± neck."""
    cyt = [(cx, p) for cx, p, ph in zip(x, pressure, phase) if ph == 1]
    return {"upstream": [c for c in cyt if c[0] < tip - neck],
            "neck": [c for c in cyt if tip - neck <= c[0] <= tip + neck],
            "downstream": [c for c in cyt if c[0] > tip + neck]}


def plasma_beside_cell(cell_x, x, pressure, phase, period, reach=4.0):
    """(x, p) of the plasma within `reach` µm upstream of the cell's rear and downstream of its front.

    cell_x: x with the cell's particles unwrapped; x: as written (plasma wrapped into the unit). Each
    plasma particle is taken at the periodic image that falls in the range, so x differences along
    the flow are true distances wherever the cell is.
    """
    mem = [cx for cx, ph in zip(cell_x, phase) if ph == 2]
    lo, hi = min(mem), max(mem)

    def near(a, b):
        return [(xi + k * period, p) for xi, p, ph in zip(x, pressure, phase) if ph == 0
                for k in (-1, 0, 1, 2) if a <= xi + k * period < b]

    return near(lo - reach, lo), near(hi, hi + reach)


def mean(values):
    return f"{statistics.mean(values):.1f}" if values else "—"


def main():
    path = sys.argv[1]
    given = [float(a) for a in sys.argv[2:5]]
    tip, period, neck = given + [24.0, 24.0, 0.8][len(given):]
    phase, pressure, x = read_frame(path)
    cell_x = [xi + period if ph in (1, 2) and xi < period / 2 else xi for xi, ph in zip(x, phase)]
    groups = cytoplasm_census(cell_x, pressure, phase, tip, neck)
    print(f"{path}: {sum(len(g) for g in groups.values())} cytoplasm particles, tip at x = {tip} µm, neck ± {neck} µm")
    for name, g in groups.items():
        print(f"  {name:10s} {len(g):4d}  mean p {mean([p for _, p in g])} Pa")
    up, down = plasma_beside_cell(cell_x, x, pressure, phase, period)
    mem = [cx for cx, ph in zip(cell_x, phase) if ph == 2]
    print(f"  membrane x in [{min(mem):.2f}, {max(mem):.2f}] µm; plasma within 4 µm upstream: mean p "
          f"{mean([p for _, p in up])} Pa, downstream: {mean([p for _, p in down])} Pa")


if __name__ == "__main__":
    main()
