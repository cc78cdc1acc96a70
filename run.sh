#!/usr/bin/env bash
# Install what is missing, build Release into build/, run the main job on the default scene:
# the funnel's geometry, then ΔP_c at the paper's point and at its resolution d = 0.15 R0 as the static
# threshold of the membrane (L-BFGS on one potential), its blocked shape, and the mean over five turns
# of the mesh with its standard error (under a minute; docs/results.md gives the threshold's mesh
# convergence, Fig. 5 and the coupled SPH runs it is checked against).
set -euo pipefail
cd "$(dirname "$0")"
./scripts/setup.sh
./build/pcrit geometry --config data/scenes/wu2015.toml --json build/geometry.json --vtk build/geometry.vtp
static=(--config data/scenes/wu2015.toml --d-over-r0 0.15 --dp-step-pa 2 --tol 1e-3)
./build/pcrit quasi-static "${static[@]}" --json build/quasi_static.json --vtk build/quasi_static_blocked.vtp
./build/pcrit critical --method quasi-static "${static[@]}" --replicas 5 --no-cache --json build/static_threshold.json \
  | tee build/static_threshold.txt
line=$(grep '^ΔP_c = ' build/static_threshold.txt)
read -r mean error wall < <(echo "$line" | sed -E 's/^ΔP_c = ([0-9.]+) ± ([0-9.]+) Pa.*; ([0-9.]+) s\)$/\1 \2 \3/')
echo "Paper (Wu et al. 2015, T = 3 µm, w = 2.4 µm, G_s = 5 µN/m, κ = 2e-19 J): ΔP_c = 4.56 Pa."
echo "This model, d = 0.15 R0: ΔP_c = $mean ± $error Pa (standard error over 5 mesh turns), $wall s of wall time."
awk -v m="$mean" 'BEGIN { printf "Model / paper = %.2f. The model'"'"'s ΔP is the whole drop ρgL over one 24 µm unit, read literally; with the funnel tip rounded to 1 µm and a 5 nm membrane–wall film the threshold converges in d (4.74 ± 0.05 Pa) and lies 1.8 %% above exact contact (4.65 ± 0.10 Pa, within one standard error of the paper'"'"'s); of the choices the paper does not give, the area modulus moves it most: a real cell'"'"'s (k_d = 10⁴ G_s) gives 5.30 ± 0.13 Pa (docs/results.md, \"ΔP_c at the paper'"'"'s point\").\n", m / 4.56 }'
