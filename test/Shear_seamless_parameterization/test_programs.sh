#!/usr/bin/env bash
# The programs as a user runs them. One CTest per function case_NAME below (CMake finds them);
# cases named case_shared_* read ../shared and carry the label "shared".
# Environment: SSP_BIN (the programs), SSP_DEMO (CGAL's demo meshes), SSP_SHARED (../shared meshes).
set -uo pipefail
P="$SSP_BIN/ssp_parameterize"
LAYOUT="$SSP_BIN/ssp_initial_layout"
FIELD="$SSP_BIN/ssp_field_and_cut"
DEMO="$SSP_DEMO"
SHARED="$SSP_SHARED"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/ssp_programs.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"

fail() { echo "FAIL: $*" >&2; exit 1; }
# json FILE EXPR: a Python expression on the parsed JSON object `j`
json() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"; }
# the theta of the last table row
now_ms() { date +%s%3N; }
# refused CMD...: the command must fail with exit code 2 (a usage error) in under a second
refused() {
  local t0; t0=$(now_ms)
  "$@" > out.txt 2> err.txt; local rc=$?
  local dt=$(( $(now_ms) - t0 ))
  [ $rc = 2 ] || fail "'$*' exited $rc, not 2: $(cat err.txt)"
  [ $dt -lt 1000 ] || fail "'$*' took $dt ms to refuse"
}
same_number() { python3 -c "import sys; a,b,t=map(float,sys.argv[1:]); sys.exit(0 if abs(a-b)<=t*max(abs(a),abs(b),1e-300) else 1)" "$1" "$2" "$3"; }

E8="$DEMO/eight.off"

# ---- ssp_parameterize: options -------------------------------------------------------------

case_default_mesh_runs_flip_free() {
  "$P" --quiet > out.txt || fail "the default run failed"
  grep -Eq '^\| iso\+shear \|.*\| 0 \|$' out.txt || fail "no flip-free iso+shear row: $(cat out.txt)"
}

case_shear_weight_changes_the_map() {
  for w in 0 1 10 1000; do "$P" "$E8" --quiet --shear-weight $w -o w$w.obj --json w$w.json > out$w.txt || fail "w=$w failed"; done
  [ "$(json w0.json 'j["runs"][0]["configuration"]')" = iso ] || fail "w=0 is not labelled iso"
  grep -q '^| iso |' out0.txt || fail "w=0 table row is not iso"
  [ "$(json w10.json 'j["runs"][0]["configuration"]')" = iso+shear ] || fail "w=10 is not labelled iso+shear"
  t0=$(json w0.json 'j["runs"][0]["theta_mean"]'); t1=$(json w1.json 'j["runs"][0]["theta_mean"]')
  t10=$(json w10.json 'j["runs"][0]["theta_mean"]'); t1000=$(json w1000.json 'j["runs"][0]["theta_mean"]')
  echo "theta: w=0 $t0, 1 $t1, 10 $t10, 1000 $t1000"
  python3 -c "import sys; a,b,c,d=map(float,sys.argv[1:]); sys.exit(0 if a>b>c>d else 1)" $t0 $t1 $t10 $t1000 \
    || fail "theta does not decrease with the shear weight: $t0 $t1 $t10 $t1000"
  ! cmp -s w1.obj w10.obj || fail "w=1 and w=10 wrote the same OBJ"
  [ "$(json w1000.json 'j["options"]["shear_weight"]')" = 1000 ] || fail "the JSON does not record the weight"
}

case_compare_runs_both_configurations() {
  "$P" "$E8" --quiet --compare --json c.json > out.txt || fail "--compare failed"
  [ "$(json c.json '",".join(r["configuration"] for r in j["runs"])')" = "iso,iso+shear" ] || fail "runs: $(cat out.txt)"
  python3 -c "import json; r=json.load(open('c.json'))['runs']; exit(0 if r[0]['theta_mean']>1.5*r[1]['theta_mean'] else 1)" \
    || fail "iso+shear is not clearly below iso"
  # the figure of --compare: both checkerboards side by side (twice as wide as high, with captions)
  "$P" "$E8" --quiet --compare --max-iterations 5 --figure cf.png --image-size 100 > /dev/null || fail "--compare --figure failed"
  python3 -c "import struct,sys; w,h=struct.unpack('>II', open('cf.png','rb').read(24)[16:24]); sys.exit(0 if w>=200 and h>100 else 1)" \
    || fail "the --compare figure is not two pictures side by side"
  refused "$P" "$E8" --compare --shear-weight 0
  grep -q -- "--shear-weight" err.txt || fail "no reason: $(cat err.txt)"
}

case_energy_option_selects_the_regularizer() {
  for e in iso mips frame smooth; do
    "$P" "$E8" --quiet --energy $e --max-iterations 15 --json $e.json > /dev/null || fail "--energy $e failed"
  done
  [ "$(json mips.json 'j["runs"][0]["configuration"]')" = MIPS+shear ] || fail "mips label"
  [ "$(json smooth.json 'j["runs"][0]["configuration"]')" = smooth+shear ] || fail "smooth label"
  # MIPS is conformal: lower k than iso; each energy gives a different map
  python3 -c "import json; k=lambda e: json.load(open(e+'.json'))['runs'][0]['k_mean']; exit(0 if k('mips')<k('iso') else 1)" || fail "MIPS k not below iso k"
  [ "$(json iso.json 'j["runs"][0]["theta_mean"]')" != "$(json frame.json 'j["runs"][0]["theta_mean"]')" ] || fail "frame = iso"
  [ "$(json iso.json 'j["runs"][0]["theta_mean"]')" != "$(json smooth.json 'j["runs"][0]["theta_mean"]')" ] || fail "smooth = iso"
  refused "$P" "$E8" --energy arap
  for e in iso mips frame smooth; do grep -q "$e" err.txt || fail "the --energy error does not list $e: $(cat err.txt)"; done
}

case_max_iterations_limits_newton() {
  "$P" "$E8" --quiet --max-iterations 0 --json m0.json > /dev/null || fail "--max-iterations 0 failed"
  "$P" "$E8" --quiet --max-iterations 3 --json m3.json > /dev/null || fail "--max-iterations 3 failed"
  [ "$(json m0.json 'j["runs"][0]["iterations"]')" = 0 ] || fail "0 iterations expected"
  [ "$(json m3.json 'j["runs"][0]["iterations"]')" = 3 ] || fail "3 iterations expected, got $(json m3.json 'j["runs"][0]["iterations"]')"
  [ "$(json m0.json 'j["runs"][0]["flipped_faces"]')" = 0 ] || fail "the initial layout has flips"
}

case_quiet_and_progress_on_stderr() {
  "$P" "$E8" > out.txt 2> err.txt || fail "run failed"
  for phase in "reading" "cross field" "cut" "seamless space" "initial layout" "it   1"; do
    grep -qi "$phase" err.txt || fail "no progress line for '$phase' on stderr: $(cat err.txt)"
  done
  ! grep -q "it   1" out.txt || fail "progress lines on stdout"
  grep -q '^| iso+shear |' out.txt || fail "no result table on stdout"
  "$P" "$E8" --quiet > out.txt 2> err.txt || fail "quiet run failed"
  [ ! -s err.txt ] || fail "--quiet printed on stderr: $(cat err.txt)"
  grep -q '^| iso+shear |' out.txt || fail "no result table with --quiet"
}

case_json_fields_escaping_and_errors() {
  mkdir -p 'we"ird\dir'
  cp "$E8" 'we"ird\dir/in"put.off'
  "$P" 'we"ird\dir/in"put.off' --quiet --max-iterations 5 --json 's"t\at.json' > /dev/null || fail "run failed"
  json 's"t\at.json' 'j["input"]' | grep -qF 'we"ird\dir/in"put.off' || fail "the input path is not kept"
  for k in format_version package_version options status runs input_notes; do
    json 's"t\at.json' "'$k' in j" | grep -q True || fail "no field $k"
  done
  for k in stop_reason error_code iterations theta_mean tau_mean k_mean xi_mean components uv_vertices; do
    json 's"t\at.json' "'$k' in j['runs'][0]" | grep -q True || fail "no run field $k"
  done
  [ -n "$(json 's"t\at.json' 'j["runs"][0]["stop_reason"]')" ] || fail "empty stop reason"
  # on failure: the JSON has the error, no OBJ
  printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n' > flat.off
  if "$P" flat.off --quiet -o bad.obj --json bad.json; then fail "a degenerate face was accepted"; fi
  [ ! -e bad.obj ] || fail "an OBJ was written on failure"
  [ "$(json bad.json 'j["status"]')" = error ] || fail "the JSON does not say error"
  json bad.json 'j["error"]' | grep -qi degenerate || fail "the JSON error does not name the problem"
  if "$P" /nonexistent/mesh.off --quiet --json missing.json; then fail "a missing file was accepted"; fi
  json missing.json 'j["error"]' | grep -q "nonexistent" || fail "the JSON error does not name the file"
}

case_pictures_image_size_and_view() {
  "$P" "$E8" --quiet --max-iterations 5 --checkerboard cb.png --theta-map th.png --uv-layout uv.png --figure fig.png --image-size 120 > /dev/null || fail "pictures failed"
  for f in cb th uv fig; do
    head -c 8 $f.png | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a' || fail "$f.png is not a PNG"
  done
  size() { python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(*struct.unpack('>II', d[16:24]))" "$1"; }
  [ "$(size cb.png)" = "120 120" ] || fail "--image-size 120 gave $(size cb.png)"
  "$P" "$E8" --quiet --max-iterations 5 --checkerboard cb2.png --image-size 120 --view 1,0,0 > /dev/null || fail "--view failed"
  ! cmp -s cb.png cb2.png || fail "--view did not change the picture"
  "$P" "$E8" --quiet --max-iterations 5 --checkerboard cb3.png --image-size 120 --view 1,0,0,0,0,1 > /dev/null || fail "--view with up failed"
  ! cmp -s cb2.png cb3.png || fail "the up vector of --view did not change the picture"
  refused "$P" "$E8" --view 1,2
  refused "$P" "$E8" --view 0,0,0
  refused "$P" "$E8" --image-size 8193
  refused "$P" "$E8" --image-size 15
}

case_help_lists_every_option() {
  "$P" --help > help.txt || fail "--help failed"
  for o in -o --energy --shear-weight --json --max-iterations --compare --quiet --repair --feature-edges --features --feature-angle \
           --field --curvature-weight --merge-cones --input-uv --checkerboard --theta-map --uv-layout --figure --image-size --view; do
    grep -q -- "$o" help.txt || fail "--help does not list $o"
  done
  "$LAYOUT" -h | grep -q -- "-o" || fail "ssp_initial_layout -h"
  "$FIELD" --help | grep -q -- "--curvature" || fail "ssp_field_and_cut --help"
}

case_input_that_is_not_a_file_is_refused() {
  mkdir d.off; mkfifo f.off
  for prog in "$P" "$LAYOUT" "$FIELD"; do
    for f in d.off f.off; do
      timeout 10 "$prog" $f > out.txt 2> err.txt; rc=$?
      [ $rc = 1 ] || fail "$prog $f exited $rc: $(cat err.txt)"
      grep -Eq "folder|regular file" err.txt || fail "$prog $f: not named: $(cat err.txt)"
    done
  done
}

case_numbers_are_parsed_strictly() {
  for bad in "--shear-weight abc" "--shear-weight 1x" "--shear-weight -1" "--shear-weight nan" "--shear-weight inf" \
             "--shear-weight ''" "--max-iterations 1.5" "--max-iterations 99999999999" "--max-iterations -3" \
             "--image-size 12e2" "--view 1,a,0"; do
    eval refused '"$P"' '"$E8"' $bad
    opt=${bad%% *}
    grep -q -- "$opt" err.txt || fail "the error for '$bad' does not name $opt: $(cat err.txt)"
  done
  refused "$P" "$E8" --shear-weight
  refused "$P" "$E8" --frobnicate
  refused "$P" "$E8" "$E8"
}

# ---- ssp_parameterize: output safety --------------------------------------------------------

case_outputs_are_checked_before_computing() {
  cp "$E8" in.off; cp in.off in.copy
  refused "$P" in.off -o in.off
  cmp -s in.off in.copy || fail "-o = input replaced the input"
  grep -q "input" err.txt || fail "no reason: $(cat err.txt)"
  refused "$P" in.off -o ./in.off
  refused "$P" in.off -o x.obj --json x.obj
  grep -q -- "-o" err.txt || fail "the clash does not name the other option: $(cat err.txt)"
  refused "$P" in.off -o x.obj --figure x.obj
  refused "$P" in.off --checkerboard p.png --theta-map p.png
  [ ! -e x.obj ] && [ ! -e p.png ] || fail "a file was written"
  mkdir adir; refused "$P" in.off -o adir
  refused "$P" in.off -o no/such/folder/x.obj
  grep -q "folder" err.txt || fail "no reason: $(cat err.txt)"
  mkfifo fifo; refused "$P" in.off -o fifo
  [ -p fifo ] || fail "the FIFO was replaced"
  ln -s in.copy link.obj; refused "$P" in.off -o link.obj
  [ -L link.obj ] && cmp -s in.copy in.off || fail "the symlink or its target changed"
  refused "$P" in.off --json /dev/null
  [ -c /dev/null ] || fail "/dev/null was replaced"
  if [ "$(id -u)" != 0 ]; then mkdir ro; chmod 555 ro; refused "$P" in.off -o ro/x.obj; fi
  # an existing folder named like the old temporary file is left alone
  mkdir out.obj.tmp; touch out.obj.tmp/keep
  "$P" in.off --quiet --max-iterations 2 -o out.obj > /dev/null || fail "run failed"
  [ -e out.obj.tmp/keep ] && [ -s out.obj ] || fail "out.obj.tmp was touched or out.obj not written"
  ls -a | grep -q '^\.out\.obj\.' && fail "a temporary file was left: $(ls -a)"
  true
}

# ---- input ---------------------------------------------------------------------------------

case_header_counts_are_checked_against_the_file_size() {
  sed '2s/.*/315 1000000000 0/' "$E8" > bomb.off
  sed '2s/.*/315 100000000 0/' "$E8" > bomb8.off
  for f in bomb.off bomb8.off; do
    python3 - "$P" "$f" <<'EOF' || fail "$f was not refused quickly and cheaply"
import resource, subprocess, sys, time
t = time.time()
r = subprocess.run([sys.argv[1], sys.argv[2], "--quiet"], capture_output=True, text=True)
dt = time.time() - t
rss_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.
print(f"{sys.argv[2]}: exit {r.returncode}, {dt:.2f} s, {rss_mb:.0f} MB: {r.stderr.strip()}")
sys.exit(0 if r.returncode == 1 and dt < 1.0 and rss_mb < 100 and "1000000" in r.stderr else 1)
EOF
  done
}

case_isolated_vertices_keep_the_numbering() {
  # eight.off with two vertices that no face uses, one at the start and one in the middle
  awk 'NR==2 {print "317 634 0"; print "9 9 9"; next} NR==100 {print; print "-9 -9 -9"; next} {print}' "$E8" > iso.off
  "$P" iso.off --max-iterations 2 -o iso.obj > out.txt 2> err.txt || fail "run failed: $(cat err.txt)"
  [ "$(grep -c '^v ' iso.obj)" = 317 ] || fail "$(grep -c '^v ' iso.obj) v lines, 317 expected"
  [ "$(sed -n '/^v /{p;q}' iso.obj)" = "v 9 9 9" ] || fail "the first vertex is not the isolated one"
  grep -qi "isolated" out.txt err.txt || fail "the isolated vertices are not reported"
  # every face refers to the same positions as in the input
  python3 - iso.off iso.obj <<'EOF' || fail "face vertices moved"
import sys
off = open(sys.argv[1]).read().split('\n'); nv = 317
P = [tuple(map(float, l.split())) for l in off[2:2+nv]]
F = [tuple(map(int, l.split()[1:])) for l in off[2+nv:] if l.strip()]
V, G = [], []
for l in open(sys.argv[2]):
    t = l.split()
    if t and t[0] == 'v': V.append(tuple(map(float, t[1:4])))
    if t and t[0] == 'f': G.append(tuple(int(c.split('/')[0]) - 1 for c in t[1:]))
assert len(G) == len(F)
assert sorted(tuple(P[i] for i in f) for f in F) == sorted(tuple(V[i] for i in g) for g in G)
EOF
}

case_obj_with_polylines_and_other_records_reads() {
  python3 - "$E8" poly.obj <<'EOF'
import sys
L = open(sys.argv[1]).read().split('\n'); nv, nf = 315, 634
out = ["mtllib m.mtl", "o eight", "g body"]
out += ["v " + L[2+i] for i in range(nv)]
out += ["vn 0 0 1", "vt 0 0", "usemtl steel", "s 1"]
F = [list(map(int, l.split()[1:])) for l in L[2+nv:2+nv+nf]]
out += ["f " + " ".join(f"{i+1}/1/1" for i in f) for f in F]
a, b, c = F[0]
out += [f"l {a+1} {b+1} {c+1}", "l 1 2"]  # a mesh-edge polyline, and (probably) a non-edge segment
open(sys.argv[2], "w").write("\n".join(out) + "\n")
EOF
  "$P" poly.obj --max-iterations 2 > out.txt 2> err.txt || fail "an OBJ with l/usemtl/o/g/s/vn/vt was refused: $(cat err.txt)"
  grep -q "^input .*2 feature edges marked from 2 polylines" out.txt || fail "the polyline feature edges are not reported: $(cat out.txt)"
  # the polylines' edges align the field (eight.off has no sharp edge of its own)
  aligned() { sed -n 's/^field .* \([0-9]*\) faces aligned.*/\1/p' "$1"; }
  [ "$(aligned out.txt)" -gt 0 ] || fail "the polyline edges do not align the field: $(cat out.txt)"
  "$P" poly.obj --max-iterations 2 --feature-edges detected > det.txt 2> /dev/null || fail "--feature-edges detected failed"
  [ "$(aligned det.txt)" = 0 ] || fail "--feature-edges detected still uses the polylines"
  "$P" poly.obj --max-iterations 2 --feature-edges polylines > pl.txt 2> /dev/null || fail "--feature-edges polylines failed"
  [ "$(aligned pl.txt)" = "$(aligned out.txt)" ] || fail "polylines alone differ from both on a mesh without sharp edges"
  "$P" "$DEMO/fandisk.off" --max-iterations 0 --feature-edges polylines > fp.txt 2> /dev/null || fail "fandisk failed"
  "$P" "$DEMO/fandisk.off" --max-iterations 0 > fb.txt 2> /dev/null || fail "fandisk failed"
  [ "$(aligned fp.txt)" -lt "$(aligned fb.txt)" ] || fail "--feature-edges polylines still uses the detected edges"
  refused "$P" poly.obj --feature-edges some
}

case_obj_has_one_vt_per_uv_vertex() {
  "$P" "$E8" --quiet --max-iterations 5 -o e.obj > out.txt || fail "run failed"
  uvs=$(sed -n 's/^cut .* \([0-9]*\) UV vertices$/\1/p' out.txt)
  [ -n "$uvs" ] || fail "no UV vertex count: $(cat out.txt)"
  [ "$(grep -c '^vt ' e.obj)" = "$uvs" ] || fail "$(grep -c '^vt ' e.obj) vt lines for $uvs UV vertices"
  [ "$(grep -c '^f ' e.obj)" = 634 ] || fail "faces"
  [ "$uvs" -lt $((3 * 634)) ] || fail "one vt per corner"
}

case_polygon_faces_are_triangulated_and_kept() {
  "$P" "$DEMO/cube_quad.off" --max-iterations 5 -o cube.obj > out.txt 2> err.txt || fail "quads refused: $(cat err.txt)"
  grep -qi "triangulat" out.txt || fail "the triangulation is not reported"
  [ "$(grep -c '^v ' cube.obj)" = 8 ] || fail "vertices added"
  # a quad is written back as a quad unless a seam runs through it (then as its two triangles):
  # on the cube every face has cones at its corners, and the cut crosses most of them
  quads=$(grep -Ec '^f( [0-9]+/[0-9]+){4}$' cube.obj); tris=$(grep -Ec '^f( [0-9]+/[0-9]+){3}$' cube.obj)
  [ $((quads * 2 + tris)) = 12 ] || fail "the OBJ's faces are not the 6 quads or their triangles: $(grep '^f ' cube.obj)"
  "$P" "$DEMO/torus_quad.off" --quiet --max-iterations 3 -o torus.obj > /dev/null || fail "torus_quad failed"
  quads=$(grep -Ec '^f( [0-9]+/[0-9]+){4}$' torus.obj); tris=$(grep -Ec '^f( [0-9]+/[0-9]+){3}$' torus.obj)
  [ $((quads * 2 + tris)) = 50 ] && [ "$quads" -ge 12 ] || fail "torus_quad: $quads quads and $tris triangles of 25 quads"
}

case_components_are_parametrized_separately() {
  "$P" "$DEMO/blobby_3cc.off" --max-iterations 10 -o b.obj --json b.json > out.txt 2> err.txt || fail "3 components refused: $(cat err.txt)"
  [ "$(json b.json 'len(j["runs"][0]["components"])')" = 3 ] || fail "not 3 components"
  [ "$(json b.json 'j["runs"][0]["flipped_faces"]')" = 0 ] || fail "flips"
  grep -q "component 3" out.txt || fail "no per-component rows: $(cat out.txt)"
  [ "$(grep -c '^f ' b.obj)" = 3417 ] || fail "faces in the OBJ"
}

case_inconsistent_orientation_is_fixed() {
  # eight.off with one face turned around
  awk 'NR==2+315+1 {print $1, $2, $4, $3; next} {print}' "$E8" > flip.off
  "$P" flip.off --max-iterations 5 --json f.json > out.txt 2> err.txt || fail "refused: $(cat err.txt)"
  grep -qi "orient" out.txt || fail "the reorientation is not reported: $(cat out.txt)"
  [ "$(json f.json 'j["runs"][0]["flipped_faces"]')" = 0 ] || fail "flips"
}

case_repair_option() {
  # two tetrahedra sharing one vertex: a non-manifold vertex
  printf 'OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 6 5\n' > nm.off
  if "$P" nm.off --quiet 2> err.txt; then fail "a non-manifold vertex was accepted"; fi
  grep -q -- "--repair" err.txt || fail "the error does not name --repair: $(cat err.txt)"
  "$P" nm.off --repair --max-iterations 5 > out.txt 2> err.txt || fail "--repair failed: $(cat err.txt)"
  grep -qi "repair" out.txt || fail "the repair is not reported"
}

case_scale_and_translation_do_not_change_the_result() {
  "$P" "$E8" --quiet --json a.json > /dev/null || fail "run failed"
  for s in 1e-100 1e100; do
    awk -v s=$s 'NR>2 && NR<=317 {printf "%.17g %.17g %.17g\n", $1*s + 1e6*s, $2*s, $3*s; next} {print}' "$E8" > s.off
    "$P" s.off --quiet --json s.json > /dev/null || fail "scale $s failed"
    for k in theta_mean tau_mean iterations cones; do
      same_number "$(json a.json "j['runs'][0]['$k']")" "$(json s.json "j['runs'][0]['$k']")" 1e-6 \
        || fail "scale $s: $k $(json a.json "j['runs'][0]['$k']") vs $(json s.json "j['runs'][0]['$k']")"
    done
  done
}

# ---- ssp_parameterize --input-uv: reducing the shear of a given map (issue 13) ---------------

# obj_layout IN OUT MODE: rewrites an OBJ with per-corner vt: "duplicated" = one vt per v, the
# vertices duplicated along the seams (each first copy in the input's order, the others after);
# "mirrored" = u -> -u (every triangle flipped); "moved" = rotated by 90 degrees, scaled by 0.01
# and translated in UV (a rotation by another angle is another map: its theta differs); "novt" =
# the faces without vt
obj_layout() {
  python3 - "$1" "$2" "$3" <<'PY'
import math, sys
src, dst, mode = sys.argv[1:]
v, vt, faces, other = [], [], [], []
for line in open(src):
    w = line.split()
    if not w: continue
    if w[0] == 'v': v.append(line)
    elif w[0] == 'vt': vt.append((float(w[1]), float(w[2])))
    elif w[0] == 'f': faces.append([tuple(int(x) for x in c.split('/')[:2]) for c in w[1:]])
out = open(dst, 'w')
if mode == 'duplicated':
    first = {}
    ids = {}
    copies = []
    for f in faces:
        for (a, t) in f:
            if a not in first: first[a] = t
    for a in range(1, len(v) + 1):
        if a in first: ids[(a, first[a])] = len(copies) + 1; copies.append((a, first[a]))
    nf = []
    for f in faces:
        g = []
        for (a, t) in f:
            if (a, t) not in ids: ids[(a, t)] = len(copies) + 1; copies.append((a, t))
            g.append(ids[(a, t)])
        nf.append(g)
    for (a, t) in copies: out.write(v[a - 1])
    for (a, t) in copies: out.write('vt %.17g %.17g\n' % vt[t - 1])
    for g in nf: out.write('f ' + ' '.join('%d/%d' % (i, i) for i in g) + '\n')
else:
    for line in v: out.write(line)
    for (x, y) in vt:
        if mode == 'mirrored': x = -x
        if mode == 'moved': x, y = -0.01 * y + 5, 0.01 * x - 3
        if mode != 'novt': out.write('vt %.17g %.17g\n' % (x, y))
    for f in faces:
        if mode == 'novt': out.write('f ' + ' '.join(str(a) for (a, t) in f) + '\n')
        else: out.write('f ' + ' '.join('%d/%d' % (a, t) for (a, t) in f) + '\n')
PY
}

case_input_uv_reduces_the_shear_of_a_given_map() {
  "$P" "$E8" --quiet --shear-weight 0 -o g.obj --json g.json > /dev/null || fail "the map without shear failed"
  "$P" g.obj --input-uv --quiet -o r.obj --json r.json > r.txt || fail "--input-uv failed: $(cat r.txt)"
  cat r.txt
  grep -q '^| given map |' r.txt || fail "no row of the given map: $(cat r.txt)"
  grep -Eq '^\| frame\+shear \|.*\| 0 \|$' r.txt || fail "no flip-free frame+shear row (the default energy)"
  [ "$(grep -c '^vt ' r.obj)" = "$(grep -c '^vt ' g.obj)" ] || fail "the result has other UV vertices (seams) than the given map"
  # the duplicated-vertex layout of the same map (welded: the same result), a copy rotated by a
  # quarter turn, scaled and translated in UV (the same result), and --energy iso
  obj_layout g.obj d.obj duplicated
  [ "$(grep -c '^v ' d.obj)" -gt "$(grep -c '^v ' g.obj)" ] || fail "the duplicated layout has no duplicated vertex"
  "$P" d.obj --input-uv --quiet --json d.json > d.txt || fail "the duplicated layout failed: $(cat d.txt)"
  grep -q "welded" d.txt || fail "the welding is not reported: $(cat d.txt)"
  obj_layout g.obj m.obj moved
  "$P" m.obj --input-uv --quiet --json m.json > /dev/null || fail "the moved copy failed"
  "$P" g.obj --input-uv --quiet --energy iso --json i.json > /dev/null || fail "--input-uv --energy iso failed"
  python3 - <<'PY' || fail "the JSON checks failed"
import json, sys
g, r, d, m, i = (json.load(open(f + '.json')) for f in 'grdmi')
rg, rr = g['runs'][0], r['runs'][0]
def check(ok, what):
    if not ok: print('FAIL:', what); sys.exit(1)
check(r['options']['input_uv'] is True, 'the JSON does not record --input-uv')
check(abs(r['given_map']['theta_mean'] - rg['theta_mean']) <= 1e-6 * rg['theta_mean'], 'the given theta is not that of the map written')
print('theta', r['given_map']['theta_mean'], '->', rr['theta_mean'])
check(rr['theta_mean'] <= 0.5 * r['given_map']['theta_mean'], 'theta is not 2x lower')
check(rr['cones'] == rg['cones'] and rr['seam_edges'] == rg['seam_edges'], 'cones or seams changed')
check(rr['flipped_faces'] == 0, 'flipped faces')
for k in ('theta_mean', 'tau_mean', 'cones', 'seam_edges', 'vertices'):
    a, b = d['runs'][0][k], rr[k]
    check(abs(a - b) <= 1e-6 * abs(b), 'duplicated layout: %s %s vs %s' % (k, a, b))
for k in ('theta_mean', 'tau_mean'):
    a, b = m['runs'][0][k], rr[k]
    check(abs(a - b) <= 1e-5 * abs(b), 'the moved copy: %s %s vs %s' % (k, a, b))
check(i['runs'][0]['configuration'] == 'iso+shear', '--energy iso with --input-uv')
PY
}

case_input_uv_errors_name_the_problem() {
  "$P" "$E8" --quiet --shear-weight 0 --max-iterations 3 -o g.obj > /dev/null || fail "the map failed"
  # no texture coordinates
  obj_layout g.obj n.obj novt
  if "$P" n.obj --input-uv --quiet -o x.obj --json x.json 2> err.txt; then fail "a mesh without vt was accepted"; fi
  grep -q "no texture coordinates" err.txt || fail "not named: $(cat err.txt)"
  [ ! -e x.obj ] || fail "an output was written"
  [ "$(json x.json 'j["status"]')" = error ] || fail "the JSON has no error"
  if "$P" "$E8" --input-uv --quiet 2> err.txt; then fail "an OFF file was accepted with --input-uv"; fi
  grep -q "no texture coordinates" err.txt || fail "OFF: not named: $(cat err.txt)"
  # every triangle flipped
  obj_layout g.obj f.obj mirrored
  if "$P" f.obj --input-uv --quiet 2> err.txt; then fail "a flipped map was accepted"; fi
  grep -q "flipped" err.txt || fail "flips not named: $(cat err.txt)"
  # options that do not apply
  refused "$P" g.obj --input-uv --field curvature
  refused "$P" g.obj --input-uv --merge-cones 0.1
  refused "$P" g.obj --input-uv --compare
}

# ---- --field curvature, --curvature-weight, --merge-cones (paper Fig. 11) --------------------

case_field_curvature_weight_and_merged_cones() {
  EL="$DEMO/elephant.off"
  "$P" "$EL" --quiet --max-iterations 0 --json s.json > /dev/null || fail "smooth failed"
  "$P" "$EL" --quiet --max-iterations 0 --field curvature --json c.json > c.txt || fail "--field curvature failed"
  "$P" "$EL" --quiet --max-iterations 0 --field curvature --merge-cones 0 --json c0.json > /dev/null || fail "--merge-cones 0 failed"
  "$P" "$EL" --quiet --max-iterations 0 --field curvature --curvature-weight 10 --json c10.json > /dev/null || fail "weight 10 failed"
  grep -q "nearby cone pairs merged" c.txt || fail "the merge is not reported: $(cat c.txt)"
  python3 - <<'PY' || fail "the JSON checks failed"
import json, sys
s, c, c0, c10 = (json.load(open(f + '.json')) for f in ('s', 'c', 'c0', 'c10'))
r = lambda j: j['runs'][0]
print('cones: smooth', r(s)['cones'], 'curvature', r(c)['cones'], '(%d pairs merged)' % r(c)['merged_cone_pairs'],
      'unmerged', r(c0)['cones'], 'weight 10', r(c10)['cones'])
def check(ok, what):
    if not ok: print('FAIL:', what); sys.exit(1)
check(r(c0)['merged_cone_pairs'] == 0, '--merge-cones 0 merged')
check(r(c)['merged_cone_pairs'] > 0, 'the default --field curvature merged nothing')
check(r(c)['cones'] < r(c0)['cones'], 'merging did not remove cones')
check(r(c0)['cones'] != r(s)['cones'], 'the curvature field has the cones of the smooth one')
check(r(c10)['theta_mean'] != r(c)['theta_mean'], '--curvature-weight changed nothing')
check(c10['options']['curvature_weight'] == 10 and c['options']['merge_cones'] == 0.05 and s['options']['field'] == 'smooth',
      'the options are not in the JSON')
PY
  # the frame energy with the curvature field, flip-free
  "$P" "$E8" --quiet --field curvature --energy frame --max-iterations 20 > f.txt || fail "frame+shear failed"
  grep -Eq '^\| frame\+shear \|.*\| 0 \|$' f.txt || fail "no flip-free frame+shear row: $(cat f.txt)"
  refused "$P" "$EL" --field bumpy
  refused "$P" "$EL" --curvature-weight 2
  refused "$P" "$EL" --field curvature --curvature-weight 0
  refused "$P" "$EL" --merge-cones -1
}

# Every mesh of CGAL's demo data: a flip-free seamless map, or the named error expected for it.
# Four parts, so that ctest -j2 runs them side by side.
declare -A expected_error=(
  [degtri_sliding.off]="degenerate face"        # 4 zero-area triangles (reads with --repair)
  [pig.stl]="non-manifold vertex"               # 421 non-manifold vertices (reads with --repair)
  [polygon_mesh.off]="non-manifold vertex"      # 2 non-manifold vertices (reads with --repair)
  [b9.ply]="no face"                            # a point cloud
)
demo_sweep() {
  local part=$1 i=0 bad=0 name
  for f in "$DEMO"/*.off "$DEMO"/*.obj "$DEMO"/*.ply "$DEMO"/*.stl; do
    [ -e "$f" ] || continue
    i=$((i + 1)); [ $((i % 4)) = "$part" ] || continue
    name=$(basename "$f")
    if "$P" "$f" --quiet --max-iterations 3 --json r.json > out.txt 2> err.txt; then
      [ "$(json r.json 'j["runs"][-1]["flipped_faces"]')" = 0 ] || { echo "FAILED $name: flipped faces"; bad=1; }
      # no vertex wrapped a full turn more or less than its cone (man.off had 6 before note 47)
      [ "$(json r.json 'j["runs"][-1]["wound_vertices"]')" = 0 ] || { echo "FAILED $name: wound vertices"; bad=1; }
      [ -z "${expected_error[$name]:-}" ] || echo "note  $name: now succeeds; remove it from expected_error"
      echo "ok    $name"
    elif [ -n "${expected_error[$name]:-}" ] && grep -q "${expected_error[$name]}" err.txt; then
      echo "named $name: ${expected_error[$name]}"
    else
      echo "FAILED $name: $(head -c 300 err.txt | tr '\n' ' ')"; bad=1
    fi
  done
  [ $i -ge 140 ] || fail "only $i demo meshes found in $DEMO"
  [ $bad = 0 ] || fail "some demo meshes failed without the error expected for them"
}
case_demo_meshes_part0() { demo_sweep 0; }
case_demo_meshes_part1() { demo_sweep 1; }
case_demo_meshes_part2() { demo_sweep 2; }
case_demo_meshes_part3() { demo_sweep 3; }

# ---- ssp_initial_layout and ssp_field_and_cut -----------------------------------------------

case_initial_layout_writes_obj() {
  "$LAYOUT" "$DEMO/elephant.off" -o elephant_init.obj > out.txt || fail "failed"
  grep -q "exact check: 0 flipped" out.txt || fail "flips: $(cat out.txt)"
  [ "$(grep -c '^f ' elephant_init.obj)" = 5558 ] || fail "faces"
  [ "$(grep -c '^vt ' elephant_init.obj)" -lt 16674 ] || fail "one vt per corner"
  cp "$E8" in.off
  refused "$LAYOUT" in.off -o in.off
  refused "$LAYOUT" in.off -o no/such/x.obj
  refused "$LAYOUT" in.off --frobnicate
}

case_field_and_cut_options() {
  "$FIELD" "$DEMO/fandisk.off" -o a > a.txt || fail "failed"
  for f in a_field.obj a_seams.obj a_cones.obj; do [ -s $f ] || fail "$f not written"; done
  sharp() { sed -n 's/^sharp edges *\([0-9]*\).*/\1/p' "$1"; }
  "$FIELD" "$DEMO/fandisk.off" -o b --feature-angle 20 > b.txt || fail "failed"
  [ "$(sharp b.txt)" -gt "$(sharp a.txt)" ] || fail "--feature-angle 20 did not add sharp edges: $(sharp a.txt) $(sharp b.txt)"
  "$FIELD" "$DEMO/fandisk.off" -o c --no-features > c.txt || fail "failed"
  [ "$(sharp c.txt)" = 0 ] || fail "--no-features left sharp edges"
  ! cmp -s a_field.obj c_field.obj || fail "--no-features did not change the field"
  "$FIELD" "$DEMO/fandisk.off" -o d --no-features --curvature 10 > d.txt || fail "failed"
  ! cmp -s c_field.obj d_field.obj || fail "--curvature did not change the field"
  refused "$FIELD" "$DEMO/fandisk.off" --feature-angle abc
  refused "$FIELD" "$DEMO/fandisk.off" --feature-angle 200
  refused "$FIELD" "$DEMO/fandisk.off" --curvature -1
  refused "$FIELD" "$DEMO/fandisk.off" -o no/such/prefix
}

# ---- ssp_parameterize --quads (issue 14) -----------------------------------------------------

# a closed all-quad manifold OBJ with Euler characteristic $2 (python3 check); prints "F V"
check_quad_obj() {
  python3 - "$1" "$2" <<'PY' || fail "$1 is not a closed quad mesh with Euler characteristic $2"
import sys
from collections import Counter
vs, fs = 0, []
for line in open(sys.argv[1]):
    t = line.split()
    if not t: continue
    if t[0] == 'v': vs += 1
    elif t[0] == 'f': fs.append([int(x.split('/')[0]) for x in t[1:]])
assert fs and all(len(f) == 4 for f in fs), "not all quads"
directed = Counter((f[i], f[(i + 1) % 4]) for f in fs for i in range(4))
assert all(c == 1 for c in directed.values()), "a directed edge twice (not oriented manifold)"
assert all((b, a) in directed for (a, b) in directed), "a boundary edge"
e = len(directed) // 2
assert vs - e + len(fs) == int(sys.argv[2]), "Euler characteristic %d" % (vs - e + len(fs))
print(len(fs), vs)
PY
}

case_quads_writes_a_closed_quad_mesh() {
  "$P" "$E8" --quiet --quads q.obj --quads-target 400 --json q.json --quads-png q.png --image-size 300 > out.txt ||
    fail "--quads failed: $(cat out.txt)"
  # the picture: a 300 x 300 PNG with dark edge lines and heat-colored quads
  python3 - q.png <<'PY' || fail "--quads-png: not the picture of a quad mesh"
import sys, struct, zlib
d = open(sys.argv[1], 'rb').read()
assert d[:8] == b'\x89PNG\r\n\x1a\n'
w, h = struct.unpack('>II', d[16:24]); assert (w, h) == (300, 300), (w, h)
i, idat = 8, b''
while i < len(d):
    n, t = struct.unpack('>I4s', d[i:i + 8]); idat += d[i + 8:i + 8 + n] if t == b'IDAT' else b''; i += 12 + n
raw = zlib.decompress(idat); stride = 3 * w + 1; rows, prev = [], bytearray(3 * w)
for r in range(h):  # undo the PNG filters (libpng chooses them per row)
    f, line = raw[r * stride], bytearray(raw[r * stride + 1:(r + 1) * stride])
    for k in range(3 * w):
        a = line[k - 3] if k >= 3 else 0; b = prev[k]; c = prev[k - 3] if k >= 3 else 0
        p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
        line[k] = (line[k] + [0, a, b, (a + b) // 2, a if pa <= pb and pa <= pc else (b if pb <= pc else c)][f]) & 255
    rows.append(line); prev = line
px = [rows[r][3 * c:3 * c + 3] for r in range(h) for c in range(w)]
dark = sum(1 for p in px if max(p) < 60); warm = sum(1 for p in px if p[0] > 200 and p[2] < 150)
assert dark > 500 and warm > 500, (dark, warm)
PY
  [ "$(json q.json "j['quads']['ok'] and j['quads']['genus'] == 2 and j['quads']['reoptimization_iterations'] > 0 and j['quads']['quality']['faces'] == j['quads']['quads'] > 0")" = True ] ||
    fail "--json: no quads object: $(json q.json "j['quads']")"
  grep -q '^quads .* genus 2, closed, manifold' out.txt || fail "no quads line: $(cat out.txt)"
  grep -q '^quality ' out.txt || fail "no quality line: $(cat out.txt)"
  read -r f1 v1 < <(check_quad_obj q.obj -2)
  # a smaller quad size gives more quads
  "$P" "$E8" --quiet --quads q2.obj --quad-size 0.03 > out2.txt || fail "--quad-size failed: $(cat out2.txt)"
  read -r f2 v2 < <(check_quad_obj q2.obj -2)
  [ "$f2" -gt "$f1" ] || fail "--quad-size 0.03 gave $f2 quads, --quads-target 400 gave $f1"
  # a mesh with boundaries: --quads makes them iso-lines of the map (boundary_iso_lines), so
  # they can be quad edges; without that holes.off was refused ("the boundary is not on
  # integer iso-lines")
  "$P" "$DEMO/holes.off" --quiet --quads qh.obj > outh.txt || fail "--quads on holes.off failed: $(cat outh.txt)"
  grep -q '^quads .* genus 0, manifold' outh.txt || fail "no open quad mesh: $(cat outh.txt)"
  [ -s qh.obj ] || fail "holes.off: no quad mesh written"
  # holes.off's quads at a +1 cone fold (a corner of scaled Jacobian <= 0): the relaxation moves
  # their vertices on the surface (--quad-relaxation, default 10 rounds), 0 keeps them
  "$P" "$DEMO/holes.off" --quiet --quads qh0.obj --quad-relaxation 0 --json qh0.json > outh0.txt || fail "--quad-relaxation 0 failed"
  "$P" "$DEMO/holes.off" --quiet --quads qh1.obj --json qh1.json > outh1.txt || fail "--quads holes.off --json failed"
  [ "$(json qh0.json "j['quads']['quality']['non_positive_corners'] > 0 and j['quads']['relaxation']['moved_vertices'] == 0")" = True ] ||
    fail "--quad-relaxation 0: $(json qh0.json "j['quads']['relaxation']")"
  [ "$(json qh1.json "j['quads']['quality']['non_positive_corners'] == 0 == j['quads']['relaxation']['folded_corners_after'] and j['quads']['relaxation']['moved_vertices'] > 0 and j['quads']['relaxation']['folded_corners_before'] == $(json qh0.json "j['quads']['quality']['non_positive_corners']")")" = True ] ||
    fail "the relaxation did not unfold holes.off's quads: $(json qh1.json "j['quads']['relaxation']")"
  grep -q '^relaxed     [1-9][0-9]* quad vertices moved on the surface: folded corners [1-9][0-9]* -> 0' outh1.txt || fail "no relaxed line: $(cat outh1.txt)"
  cmp -s qh0.obj qh1.obj && fail "--quad-relaxation 0 wrote the relaxed quads"
  # the rounded map is re-optimized with the integers fixed (--quad-iterations, default 30), with
  # the run's energy (--shear-weight, --energy): its energy line says so
  grep -q '^integers    fixed [0-9]* unknowns; energy [0-9.]* -> [0-9.]* in [1-9][0-9]* Newton iterations, ' out.txt ||
    fail "no re-optimization line: $(cat out.txt)"
  "$P" "$E8" --quiet --quads q4.obj --quads-target 400 --quad-iterations 0 > out4.txt || fail "--quad-iterations 0 failed"
  grep -q '^integers    the rounded map, not re-optimized' out4.txt || fail "--quad-iterations 0 re-optimized: $(cat out4.txt)"
  "$P" "$E8" --quiet --quads q4.obj --quads-target 400 --quad-iterations 1 > out5.txt || fail "--quad-iterations 1 failed"
  grep -q ' in 1 Newton iterations' out5.txt || fail "--quad-iterations 1: $(grep integers out5.txt)"
  start_energy() { sed -n 's/^integers .* energy \([0-9.]*\) -> .*/\1/p' "$1"; }
  "$P" "$E8" --quiet --quads q4.obj --quads-target 400 --shear-weight 0 > out6.txt || fail "--shear-weight 0 --quads failed"
  "$P" "$E8" --quiet --quads q4.obj --quads-target 400 --energy mips > out7.txt || fail "--energy mips --quads failed"
  python3 -c "import sys; d, s, m = map(float, sys.argv[1:]); sys.exit(0 if s < d and m < d - 1 else 1)" \
    "$(start_energy out.txt)" "$(start_energy out6.txt)" "$(start_energy out7.txt)" ||
    fail "the re-optimization's energy ignores --shear-weight or --energy: $(start_energy out.txt) $(start_energy out6.txt) $(start_energy out7.txt)"
  refused "$P" "$E8" --quads q3.obj --quad-iterations -1
  refused "$P" "$E8" --quads q3.obj --quad-relaxation -1
  refused "$P" "$E8" --quads-png q3.png
  refused "$P" "$E8" --quads q3.obj --quad-size 0
  refused "$P" "$E8" --quads q3.obj --quads-target x
  refused "$P" "$E8" --quads no/such/dir/q.obj
  [ ! -e q3.obj ] || fail "a refused run wrote q3.obj"
}

# --quads cancels the opposite cones closer than 1.5 quad sizes (parameterization_options_for_quads);
# --merge-cones, given, replaces that (0: every cone of the smooth field kept)
case_quads_merge_cones_at_the_quad_scale() {
  F="$DEMO/fandisk.off"
  "$P" "$F" --quiet --quads q.obj --json q.json > out.txt || fail "--quads on fandisk failed: $(cat out.txt)"
  "$P" "$F" --quiet --quads q0.obj --merge-cones 0 --json q0.json > out0.txt || fail "--quads --merge-cones 0 failed: $(cat out0.txt)"
  "$P" "$F" --quiet --max-iterations 0 --json plain.json > outp.txt || fail "fandisk without --quads failed"
  merged=$(json q.json "j['runs'][-1]['merged_cone_pairs']"); kept=$(json q0.json "j['runs'][-1]['merged_cone_pairs']")
  cones=$(json q.json "j['runs'][-1]['cones']"); all=$(json q0.json "j['runs'][-1]['cones']")
  [ "$merged" -gt 0 ] && [ "$kept" = 0 ] && [ "$cones" -lt "$all" ] ||
    fail "--quads merged $merged pairs ($cones cones), --merge-cones 0 $kept ($all cones)"
  [ "$(json plain.json "j['runs'][-1]['merged_cone_pairs']")" = 0 ] || fail "a run without --quads merged cones"
  [ "$(json q.json "j['quads']['ok']")" = True ] && [ "$(json q0.json "j['quads']['ok']")" = True ] ||
    fail "no quad mesh: $(json q.json "j['quads']") / $(json q0.json "j['quads']")"
  # the quantization's rounding moves and flips in the JSON and the summary line
  [ "$(json q.json "j['quads']['rounding_moves'] >= 0 and j['quads']['flipped_faces'] == 0")" = True ] ||
    fail "--json: no rounding_moves / flipped_faces: $(json q.json "j['quads']")"
  grep -q "^quads .* [0-9]* rounding moves, " out.txt || fail "no rounding moves in the quads line: $(cat out.txt)"
  grep -q "cones closer than 1.5 quad sizes" <("$P" --help 2>&1) || fail "--help does not say what --quads merges"
}

# ---- with ../shared ------------------------------------------------------------------------

case_features_iso_align_off_and_feature_angle() {
  F="$DEMO/fandisk.off"
  for m in iso align off; do
    "$P" "$F" --max-iterations 0 --features $m --json $m.json > $m.txt 2> /dev/null || fail "--features $m failed"
  done
  iso_edges() { json "$1" "j['runs'][0]['iso_line_edges']"; }
  aligned() { sed -n 's/^field .* \([0-9]*\) faces aligned.*/\1/p' "$1"; }
  [ "$(iso_edges iso.json)" -gt 600 ] || fail "--features iso: $(iso_edges iso.json) iso-line edges on fandisk"
  [ "$(iso_edges align.json)" = 0 ] || fail "--features align still constrains the map"
  "$P" "$F" --max-iterations 0 --json default.json > /dev/null 2>&1 || fail "the default failed"
  [ "$(iso_edges default.json)" = "$(iso_edges iso.json)" ] || fail "the default is not iso"
  # hand.off: no injective layout keeps all its (spurious) feature edges as iso-lines; some are
  # released, reported, and the map is flip-free
  "$P" "$DEMO/hand.off" --max-iterations 0 --json hand.json > hand.txt 2> /dev/null || fail "hand.off failed"
  [ "$(json hand.json "j['runs'][0]['iso_line_released_for_layout']")" -gt 0 ] || fail "hand.off: nothing released"
  [ "$(iso_edges hand.json)" -gt 0 ] || fail "hand.off: every iso-line released"
  [ "$(json hand.json "j['runs'][-1]['flipped_faces']")" = 0 ] || fail "hand.off: flipped faces"
  grep -q "released for the layout [1-9]" hand.txt || fail "hand.off: the iso-lines line does not say what was released"

  [ "$(aligned align.txt)" -gt 0 ] || fail "--features align does not align the field"
  [ "$(aligned off.txt)" = 0 ] || fail "--features off still aligns the field: $(aligned off.txt)"
  [ "$(json iso.json "j['options']['features']")" = iso ] || fail "options.features not in the JSON"
  "$P" "$F" --max-iterations 0 --features iso --feature-angle 20 --json a20.json > /dev/null 2>&1 || fail "--feature-angle 20 failed"
  "$P" "$F" --max-iterations 0 --features iso --feature-angle 100 --json a100.json > /dev/null 2>&1 || fail "--feature-angle 100 failed"
  [ "$(iso_edges a20.json)" -gt "$(iso_edges iso.json)" ] || fail "--feature-angle 20 did not add feature edges"
  [ "$(iso_edges a100.json)" -lt "$(iso_edges iso.json)" ] || fail "--feature-angle 100 did not remove feature edges"
  refused "$P" "$F" --features some
  refused "$P" "$F" --feature-angle 200
}

case_shared_camelhead_flip_free() {
  "$P" "$SHARED/camelhead.off" --quiet > out.txt || fail "failed"
  grep -Eq '^\| iso\+shear \|.*\| 0 \|$' out.txt || fail "no flip-free row: $(cat out.txt)"
}

# sh1.stl's spikes make cones of index 3 (a quad vertex of valence 1): --quads caps the index at 2
# (Parameterization_options::max_cone_index), without which every grid size was refused ("a cell
# with a repeated vertex")
case_shared_quads_on_sh1_with_spikes() {
  "$P" "$SHARED/sh1.stl" --quiet --quads q.obj > out.txt || fail "--quads on sh1.stl failed: $(cat out.txt)"
  grep -q '^quads .* genus 2, closed, manifold' out.txt || fail "no closed genus-2 quad mesh: $(cat out.txt)"
  check_quad_obj q.obj -2 > /dev/null
}

case_shared_nonmanifold_is_refused_with_a_name() {
  if "$P" "$SHARED/nonmanifold/dragon_vrip_res4.ply" --quiet 2> err.txt; then fail "accepted"; fi
  grep -qi "non-manifold" err.txt || fail "not named: $(cat err.txt)"
}

c="${1:?case name}"
declare -F "case_$c" > /dev/null || fail "no case $c"
"case_$c"
echo "case $c passed"
