#!/bin/bash
# Quads from iso+shear (the program's default, --quads at its default 1000 quads) against quads
# from iso alone (--shear-weight 0) at the quad size h the iso+shear run reached (issue 14's
# table): the program's JSON for both, then summarize_quads.py prints the table.
# usage: quads_iso_vs_shear.sh SSP_PARAMETERIZE OUT_DIR MESH...
# Runs two meshes at a time; a run whose JSON exists in OUT_DIR is kept (re-run by removing it).
# Files are named by the mesh's base name: give meshes of distinct base names.
set -u
bin=$1; out=$2; shift 2
mkdir -p "$out"
one() {
  local p=$1 m
  m=$(basename "$p"); m=${m%.*}
  [ -s "$out/$m.shear.json" ] || timeout 1800 "$bin" "$p" --quads "$out/$m.shear.q.obj" --json "$out/$m.shear.json" > "$out/$m.shear.log" 2>&1
  local h
  h=$(python3 -c "import json,sys; q=json.load(open(sys.argv[1]))['quads']; print(q['quad_size'] if q and q['ok'] else '')" "$out/$m.shear.json" 2>/dev/null)
  [ -n "$h" ] || return 0
  [ -s "$out/$m.iso.json" ] || timeout 1800 "$bin" "$p" --shear-weight 0 --quads "$out/$m.iso.q.obj" --quad-size "$h" --json "$out/$m.iso.json" > "$out/$m.iso.log" 2>&1
}
i=0
for p in "$@"; do
  one "$p" &
  i=$((i + 1))
  [ $((i % 2)) -eq 0 ] && wait
done
wait
python3 "$(dirname "$0")/summarize_quads.py" "$out"
