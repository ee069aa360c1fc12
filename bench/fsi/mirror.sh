#!/usr/bin/env bash
# bench/fsi/mirror.sh OUT_DIR [H_FLUID H_SOLID]
#
# What the mean of uy owes to the code and what to the mesh (docs/validation.md, "The mean of uy
# and the mesh"): FSI3 from rest to t = 5.5 s, three runs at fluid / solid sizes H_FLUID /
# H_SOLID (default 0.0075 / 0.01125):
#   scene     the scene as it is;
#   exact     the scene run's own meshes reflected node by node about y = H/2 (build/bin/mirror-msh):
#             a mirror-symmetric scheme gives the mirrored motion, uy mean -(scene's);
#   remeshed  the reflected geometry (cylinder and flag at y = 0.21) meshed anew by Gmsh: another
#             mesh of the same size, whose uy mean differs from -(scene's) by the meshes' own bias.
# Prints the tip statistics and the lift mean of each. Environment: FSI_BUILD (default build).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${FSI_BUILD:-$root/build}
out=${1:?usage: bench/fsi/mirror.sh OUT_DIR [H_FLUID H_SOLID]}
hf=${2:-0.0075}
hs=${3:-0.01125}
scene=$root/configs/turek-hron-fsi3
mkdir -p "$out"
sets=(--set time.end_time=5.5 --no-plot --force)
sizes=(--set fluid.mesh.size="$hf" --set solid.mesh.size="$hs")

# The reflected geometry: yc = H - 0.2 = 0.21 in both .geo files, the refinement box and the flag
# edges moved with it, the tip point A at (0.6, 0.21).
remeshed=$out/scene-remeshed
rm -rf "$remeshed" && cp -r "$scene" "$remeshed"
sed -i 's/yc = 0.2; r = 0.05;/yc = 0.21; r = 0.05;/; s/box_y0 = {0.13,/box_y0 = {0.14,/;
        s/box_y1 = {0.27,/box_y1 = {0.28,/' "$remeshed/fluid.geo"
sed -i 's/^xc = 0.2; yc = 0.2; r = 0.05;/xc = 0.2; yc = 0.21; r = 0.05;/;
        s/^y0 = 0.19; y1 = 0.21;/y0 = 0.20; y1 = 0.22;/' "$remeshed/solid.geo"
sed -i 's/{name: A, x: \[0.6, 0.2\]}/{name: A, x: [0.6, 0.21]}/' "$remeshed/solid.yaml"
for f in fluid.geo solid.geo solid.yaml; do
  ! cmp -s "$scene/$f" "$remeshed/$f" || { echo "mirror.sh: $f was not reflected" >&2; exit 1; }
done

"$build/bin/fsirun" "$scene" "${sizes[@]}" "${sets[@]}" --output "$out/run-scene" > "$out/run-scene.log" 2>&1
"$build/bin/fsirun" "$remeshed" "${sizes[@]}" "${sets[@]}" --output "$out/run-remeshed" \
  > "$out/run-remeshed.log" 2>&1

# The exact reflection: the scene run's .msh files mirrored, given as the meshes of a copy.
exact=$out/scene-exact
rm -rf "$exact" && cp -r "$remeshed" "$exact"  # the tip point at (0.6, 0.21) already
for p in fluid solid; do
  "$build/bin/mirror-msh" "$out/run-scene/$p.msh" "$exact/$p.msh" 0.41
  sed -i "s|^  file: $p.geo|  file: $p.msh|; /^  size: /d" "$exact/$p.yaml"
done
"$build/bin/fsirun" "$exact" "${sets[@]}" --output "$out/run-exact" > "$out/run-exact.log" 2>&1

for run in scene exact remeshed; do
  printf '%-9s' "$run"
  awk '/^(nodes|tip_x_mean|tip_x_amplitude|tip_y_mean|tip_y_amplitude|tip_y_frequency|lift_mean|wall_time_s):/ {
         printf " %s %.5g", $1, $2 } END { print "" }' "$out/run-$run/summary.yaml"
done
