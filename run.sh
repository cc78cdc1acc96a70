#!/usr/bin/env bash
# Install what is missing, build Release into build/, run the main job on the default scene:
# the funnel's geometry, then ΔP_c at the paper's point and at its resolution d = 0.15 R0 from
# the quasi-static membrane model (a few minutes; docs/results.md gives its mesh convergence,
# Fig. 5 and the coupled SPH runs it is checked against).
set -euo pipefail
cd "$(dirname "$0")"
./scripts/setup.sh
./build/pcrit geometry --config data/scenes/wu2015.toml --json build/geometry.json --vtk build/geometry.vtp
./build/pcrit quasi-static --config data/scenes/wu2015.toml --d-over-r0 0.15 --dp-step-pa 2 --tol 0.02 \
  --json build/quasi_static.json --vtk build/quasi_static_blocked.vtp
echo "Paper (Wu et al. 2015, T = 3 µm, w = 2.4 µm, G_s = 5 µN/m, κ = 2e-19 J): ΔP_c = 4.56 Pa."
