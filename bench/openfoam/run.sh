#!/usr/bin/env bash
# DFG 2D-2 (Schaefer & Turek 1996, Re 100) with OpenFOAM's pimpleFoam, serial, one mesh per argument.
#
#   bench/openfoam/run.sh [MESH_SIZE...]       (default: 0.006 0.003 0.002)
#
# MESH_SIZE is the cell size h [m] on the cylinder; the in-plane size field is that of our own mesh
# (configs/dfg-2d-1/dfg-2d.geo: h + 0.1 * distance, <= 4 h in the near wake, <= 12 h), but meshed
# with quads and extruded one cell thick (2D finite volumes, `empty` front/back).
# For each h: Gmsh -> gmshToFoam -> patch types -> parabolic inlet list -> checkMesh -> pimpleFoam ->
# c_D,max, c_L,max, St over the whole lift periods of the last WINDOW seconds (detected from the
# upward crossings of c_L through its mean, not picked by hand) -> one CSV row.
#
# Environment (defaults): OUT=/tmp/openfoam-dfg-2d-2  END_TIME=8  WINDOW=2  MAXCO=0.5
#   DT= (empty: adjustable step at MAXCO; a number: fixed step)  DIVU=linear  NNONORTH=0  DZ=0.01
#   GMSH_ARGS= (extra Gmsh options, e.g. "-setnumber h_wake 0.006" for a finer near wake than 4 h)
# Needs: openfoam (Debian 12: OpenFOAM v1912, `apt-get install openfoam`), gmsh, python3.
# Output: $OUT/h<h>/ (case, log.*), $OUT/results.csv (appended; header written when new).
set -euo pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
OUT=${OUT:-/tmp/openfoam-dfg-2d-2}
END_TIME=${END_TIME:-8}
WINDOW=${WINDOW:-2}
MAXCO=${MAXCO:-0.5}
DT=${DT:-}
DIVU=${DIVU:-linear}
NNONORTH=${NNONORTH:-0}
DZ=${DZ:-0.01}
GMSH_ARGS=${GMSH_ARGS:-}
SIZES=("$@")
[ ${#SIZES[@]} -gt 0 ] || SIZES=(0.006 0.003 0.002)

# Debian's OpenFOAM puts the binaries on PATH; they only need to find etc/controlDict.
# (Sourcing /usr/share/openfoam/etc/bashrc works too but complains about missing bin/ helpers.)
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
export FOAM_ETC=${FOAM_ETC:-$WM_PROJECT_DIR/etc}
export FOAM_SIGFPE=true
for tool in gmsh gmshToFoam checkMesh pimpleFoam python3; do
  command -v "$tool" >/dev/null || { echo "run.sh: $tool not found" >&2; exit 1; }
done

mkdir -p "$OUT"
CSV=$OUT/results.csv
COLS="solver,h_m,cells,dt_min_s,dt_max_s,maxCo,cd_max,cl_max,strouhal,err_cd_pct,err_cl_pct,err_st_pct,clmax_spread,periods,exec_time_s,clock_time_s,ranks,date,command"
[ -s "$CSV" ] || echo "$COLS" > "$CSV"
echo "$COLS"

for h in "${SIZES[@]}"; do
  case_dir=$OUT/h$h
  rm -rf "$case_dir"
  cp -r "$HERE/case" "$case_dir"
  cd "$case_dir"
  if [ -n "$DT" ]; then adjust=no; dt0=$DT; else adjust=yes; dt0=1e-4; fi
  aref=$(python3 -c "print(0.1 * $DZ)")
  sed -i "s/ENDTIME/$END_TIME/g; s/DT0/$dt0/; s/ADJUST/$adjust/; s/MAXCO/$MAXCO/; s/AREF/$aref/" system/controlDict
  sed -i "s/DIVU/$DIVU/" system/fvSchemes
  sed -i "s/NNONORTH/$NNONORTH/" system/fvSolution

  gmsh -3 -setnumber h "$h" -setnumber dz "$DZ" $GMSH_ARGS "$HERE/dfg-2d-2-of.geo" -o mesh.msh > log.gmsh 2>&1
  gmshToFoam mesh.msh > log.gmshToFoam 2>&1
  python3 "$HERE/of_tools.py" boundary .
  python3 "$HERE/of_tools.py" inlet . 1.5 0.41
  checkMesh > log.checkMesh 2>&1
  grep -q "Mesh OK" log.checkMesh || { echo "run.sh: checkMesh failed for h = $h (see $case_dir/log.checkMesh)" >&2; exit 1; }
  cells=$(awk '/^ *cells:/ {print $2; exit}' log.checkMesh)

  echo "# h = $h: $cells cells, pimpleFoam to t = $END_TIME s ($(date -u +%H:%M:%S) UTC)" >&2
  pimpleFoam > log.pimpleFoam 2>&1
  exec_t=$(grep '^ExecutionTime' log.pimpleFoam | tail -1 | awk '{print $3}')
  clock_t=$(grep '^ExecutionTime' log.pimpleFoam | tail -1 | awk '{print $7}')

  python3 "$HERE/of_tools.py" analyse . "$WINDOW" > analysis.txt
  get() { awk -F= -v k="$1" '$1 == k {print $2}' analysis.txt; }
  cd_max=$(get cd_max); cl_max=$(get cl_max); st=$(get strouhal)
  err() { python3 -c "print('%+.2f' % (100 * ($1 - $2) / $2))"; }
  # references: midpoints of the 1996 intervals (Schäfer & Turek 1996; docs/references.md)
  row="pimpleFoam,$h,$cells,$(get dt_min),$(get dt_max),${DT:+fixed}${DT:-$MAXCO},$cd_max,$cl_max,$st,$(err "$cd_max" 3.23),$(err "$cl_max" 1.00),$(err "$st" 0.300),$(get clmax_spread),$(get periods),$exec_t,$clock_t,1,$(date -u +%Y-%m-%dT%H:%MZ),OUT=$OUT END_TIME=$END_TIME WINDOW=$WINDOW MAXCO=$MAXCO DT=$DT DIVU=$DIVU${GMSH_ARGS:+ GMSH_ARGS='$GMSH_ARGS'} bench/openfoam/run.sh $h"
  echo "$row"
  echo "$row" >> "$CSV"
  cd - > /dev/null
done
