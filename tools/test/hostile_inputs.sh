#!/usr/bin/env bash
# Hostile manifests and meshes (the reliability issue, item 6): absurd intrinsics, poses that are not finite or not
# rigid, paths that leave the dataset, duplicate ids, JSON nested 100,000 deep in every JSON reader the program has,
# PLY headers that claim billions of elements, out-of-range face indices, a truncated glb. Each must give one line on
# stderr and a non-zero exit, never a crash (a signal), with memory bounded: every command runs under ulimit -v 4 GiB.
# Then what the fuzz targets found (fuzz/regressions), each through the command a user would run.
# Usage: hostile_inputs.sh AUTOLAND WORKDIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
py=python3

# bounded NAME COMMAND...: one_line_error under a 4 GiB address-space limit; a signal (rc >= 128) is a crash. Under
# AddressSanitizer (AUTOLAND_SANITIZED, the asan preset) the limit is ASan's own (its shadow memory alone is terabytes
# of address space): an RSS limit of 4 GiB, and allocations beyond 4 GiB refused.
limited() {  # COMMAND... under those limits, its output in out.txt and err.txt
  if [[ -n ${AUTOLAND_SANITIZED:-} ]]; then
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=4096:max_allocation_size_mb=4096:allocator_may_return_null=1" \
      "$@" >"$work/out.txt" 2>"$work/err.txt"
  else
    (ulimit -v 4194304 && "$@") >"$work/out.txt" 2>"$work/err.txt"
  fi
}
bounded() {
  local name=$1
  shift
  limited "$@"
  local rc=$?
  if [[ $rc -ne 0 && $rc -lt 124 && $(wc -l <"$work/err.txt") -eq 1 ]]; then
    pass "$name: rc=$rc: $(cut -c1-200 "$work/err.txt")"
  else
    fail "$name: rc=$rc, stderr:"
    head -n 5 "$work/err.txt"
  fi
}

"$bin" dataset analytic --world pole --out "$work/pole" >/dev/null || fail "dataset analytic"
scene=analytic-pole
deep="$work/deep.json"
$py -c "print('[' * 100000 + ']' * 100000)" >"$deep"
deep_object="$work/deep_object.json"  # an object, so that a reader gets past the first check into the nesting
$py -c "print('{\"format\": \"x\", \"version\": 1, \"a\": ' + '{\"a\": ' * 100000 + '1' + '}' * 100001)" >"$deep_object"

# variant NAME PYTHON: a copy of the pole dataset edited by PYTHON, which sees `d` (dataset.json) and `frames`
# (the records of frames.jsonl) and may change either.
variant() {
  local name=$1 edit=$2
  rm -rf "${work:?}/$name"
  cp -r "$work/pole" "$work/$name"
  $py - "$work/$name" "$scene" "$edit" <<'PY'
import json, sys
root, scene, edit = sys.argv[1:4]
d = json.load(open(root + '/dataset.json'))
frames = [json.loads(l) for l in open(root + '/' + scene + '/frames.jsonl')]
exec(edit)
json.dump(d, open(root + '/dataset.json', 'w'))
open(root + '/' + scene + '/frames.jsonl', 'w').write(''.join(json.dumps(f) + '\n' for f in frames))
PY
}

variant wide "d['intrinsics']['width'] = 100000"
bounded "width 10^5" "$bin" detect --dataset "$work/wide" --out "$work/o"
variant widthint "d['intrinsics']['width'] = 6.6e107"
bounded "a width no int holds (a cast to int was undefined)" "$bin" detect --dataset "$work/widthint" --out "$work/o"
variant fx0 "d['intrinsics']['fx'] = 0"
bounded "fx 0" "$bin" detect --dataset "$work/fx0" --out "$work/o"
variant fxhuge "d['intrinsics']['fx'] = 1e308"
bounded "fx 1e308" "$bin" detect --dataset "$work/fxhuge" --out "$work/o"
variant cxfar "d['intrinsics']['cx'] = -1e12"
bounded "a principal point 10^12 px off" "$bin" detect --dataset "$work/cxfar" --out "$work/o"
variant fxnan "d['intrinsics']['fx'] = float('nan')"  # Python writes NaN, which is no JSON
bounded "fx NaN (not JSON)" "$bin" detect --dataset "$work/fxnan" --out "$work/o"
variant poseinf "frames[0]['T_W_C'][3] = 1e308 * 10"
bounded "a pose with inf (not JSON)" "$bin" detect --dataset "$work/poseinf" --out "$work/o"
variant posebig "frames[0]['T_W_C'][3] = 1e308"
bounded "a pose 1e308 m away" "$bin" detect --dataset "$work/posebig" --out "$work/o"
variant posescaled "frames[0]['T_W_C'][0] *= 2; frames[0]['T_W_C'][5] *= 2; frames[0]['T_W_C'][10] *= 2"
bounded "a pose that is not rigid" "$bin" detect --dataset "$work/posescaled" --out "$work/o"
variant posenull "frames[0]['T_W_C'][4] = None"
bounded "a pose with null" "$bin" detect --dataset "$work/posenull" --out "$work/o"
variant escape "frames[0]['files']['depth']['path'] = '../../../../../../etc/passwd'"
bounded "a path that leaves the dataset" "$bin" detect --dataset "$work/escape" --out "$work/o"
variant absolute "frames[0]['files']['depth']['path'] = '/etc/passwd'"
bounded "an absolute path" "$bin" detect --dataset "$work/absolute" --out "$work/o"
variant dup "frames.append(frames[0])"
bounded "a duplicate frame id" "$bin" detect --dataset "$work/dup" --out "$work/o"
bounded "verify: a duplicate frame id" "$bin" dataset verify "$work/dup"

# JSON nested 100,000 deep in every JSON reader.
rm -rf "$work/deepds" && cp -r "$work/pole" "$work/deepds" && cp "$deep" "$work/deepds/dataset.json"
bounded "deep dataset.json" "$bin" detect --dataset "$work/deepds" --out "$work/o"
rm -rf "$work/deepframes" && cp -r "$work/pole" "$work/deepframes" && cp "$deep" "$work/deepframes/$scene/frames.jsonl"
bounded "deep frames.jsonl line" "$bin" detect --dataset "$work/deepframes" --out "$work/o"
rm -rf "$work/deepds2" && cp -r "$work/pole" "$work/deepds2" && cp "$deep_object" "$work/deepds2/dataset.json"
bounded "deep dataset.json (an object)" "$bin" detect --dataset "$work/deepds2" --out "$work/o"
bounded "deep params file" "$bin" detect --dataset "$work/pole" --params "$deep" --out "$work/o"
bounded "deep params file (an object)" "$bin" detect --dataset "$work/pole" --params "$deep_object" --out "$work/o"
bounded "deep sites.json" "$bin" eval regress --golden "$deep" --sites "$deep"
bounded "deep sites.json (an object)" "$bin" eval regress --golden "$deep_object" --sites "$deep_object"
printf 'o thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$work/tri.obj"
bounded "deep class map" "$bin" scene import "$work/tri.obj" --classes "$deep" --out "$work/s0"
bounded "deep class map (an object)" "$bin" scene import "$work/tri.obj" --classes "$deep_object" --out "$work/s0"
"$bin" scene generate --preset test-pole --out "$work/scene" >/dev/null || fail "scene generate"
rm -rf "$work/deepscene" && cp -r "$work/scene" "$work/deepscene" && cp "$deep" "$work/deepscene/scene.json"
bounded "deep scene.json" "$bin" render --scene "$work/deepscene" --positions 1 --out "$work/r1"
cp "$deep_object" "$work/deepscene/scene.json"
bounded "deep scene.json (an object)" "$bin" render --scene "$work/deepscene" --positions 1 --out "$work/r2"
bounded "deep hinzmann model" "$bin" detect --method hinzmann --model "$deep" --dataset "$work/pole" --out "$work/o"

# Meshes as `autoland scene import` reads them (assimp).
echo '{"rules": [{"pattern": ".*", "class": "Rocks"}]}' >"$work/map.json"
printf 'ply\nformat ascii 1.0\nelement vertex 3000000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$work/billions.ply"
# The body is checked against the header before assimp reads it (scenes/src/scenes/ply_header.hpp), so the claimed
# billions are refused before assimp's new[] meets them (under ASan too, whose operator new would abort).
bounded "PLY claiming 3 billion vertices (ascii)" "$bin" scene import "$work/billions.ply" --classes "$work/map.json" --out "$work/s1"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\nelement face 2000000000\nproperty list uchar int vertex_indices\nend_header\nabcd' >"$work/billions_bin.ply"
bounded "PLY claiming 2 billion vertices and faces (binary)" "$bin" scene import "$work/billions_bin.ply" --classes "$work/map.json" --out "$work/s2"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99\n' >"$work/badindex.ply"
bounded "PLY with a face index out of range" "$bin" scene import "$work/badindex.ply" --classes "$work/map.json" --out "$work/s3"
# Surveys as `autoland scene import-survey` reads them: the real warsaw_small.las (test/data/real) cut short, with a
# point count of 4 billion, a record length shorter than its format; and a cell of zero, a window without points.
las="$(dirname "$0")/../../test/data/real/warsaw_small.las"
head -c 20000 "$las" >"$work/short.las"
bounded "LAS whose header claims more points than it holds" "$bin" scene import-survey "$work/short.las" --out "$work/v1"
$py -c "import sys, struct; b = bytearray(open(sys.argv[1], 'rb').read()); struct.pack_into('<I', b, 107, 4000000000); open(sys.argv[2], 'wb').write(b)" "$las" "$work/billions.las"
bounded "LAS claiming 4 billion points" "$bin" scene import-survey "$work/billions.las" --out "$work/v2"
$py -c "import sys, struct; b = bytearray(open(sys.argv[1], 'rb').read()); struct.pack_into('<H', b, 105, 20); open(sys.argv[2], 'wb').write(b)" "$las" "$work/short_record.las"
bounded "LAS record length shorter than its format" "$bin" scene import-survey "$work/short_record.las" --out "$work/v3"
bounded "survey cell of zero" "$bin" scene import-survey "$las" --cell 0 --out "$work/v4"
bounded "survey window outside the data" "$bin" scene import-survey "$las" --window 0,0,10 --out "$work/v5"
bounded "survey file that is not there" "$bin" scene import-survey "$work/none.las" --out "$work/v6"
# Elevation rasters through GDAL: one without georeferencing (a bare PNG), a GeoTIFF cut short, a texture that is not there.
$py -c "import sys, zlib, struct
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
raw = b''.join(b'\\0' + b'\\x80' * 8 for _ in range(8))
open(sys.argv[1], 'wb').write(b'\\x89PNG\\r\\n\\x1a\\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 8, 8, 8, 0, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))" "$work/plain.png"
bounded "raster without georeferencing" "$bin" scene import-survey "$work/plain.png" --out "$work/v7"
printf 'II*\0\x08\0\0\0\xff\xff' >"$work/short.tif"
bounded "GeoTIFF cut short" "$bin" scene import-survey "$work/short.tif" --out "$work/v8"
bounded "orthophoto beside a LAS file" "$bin" scene import-survey "$las" --ortho "$work/plain.png" --out "$work/v9"
printf 'mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n' >"$work/textured.obj"
printf 'newmtl m\nmap_Kd no-such-image.png\n' >"$work/t.mtl"
bounded "mesh whose texture is not there" "$bin" scene import "$work/textured.obj" --classes "$work/map.json" --out "$work/s6"
head -c 3000 "$work/scene/scene.glb" >"$work/truncated.glb"
bounded "a truncated glb" "$bin" scene import "$work/truncated.glb" --classes "$work/map.json" --out "$work/s4"
printf 'v 0 0 0\nv 1 0 0\nf 1 2 3000000000\n' >"$work/badindex.obj"
bounded "OBJ with a face index out of range" "$bin" scene import "$work/badindex.obj" --classes "$work/map.json" --out "$work/s5"
for o in s0 s1 s2 s3 s4 s5; do [[ -e $work/$o/scene.json ]] && fail "$o: a scene was written despite the error"; done

# What the fuzz targets found (fuzz/regressions, docs/reliability.md), through the program as a user meets it, each
# under a 60 s limit (a hang is a failure). A regression file starts with the byte that chose its reader.
reg=$(cd "$(dirname "$0")/../../fuzz/regressions" && pwd)
body() { tail -c +2 "$reg/$1"; }
body mesh_import/ply-without-end-header >"$work/noend.ply"
bounded "PLY without end_header (assimp looped forever)" timeout 60 "$bin" scene import "$work/noend.ply" --classes "$work/map.json" --out "$work/s6"
body mesh_import/ply-vertical-tabs-before-end-header >"$work/vtabs.ply"
bounded "PLY with vertical tabs before end_header (assimp read on forever)" timeout 60 "$bin" scene import "$work/vtabs.ply" --classes "$work/map.json" --out "$work/s13"
body mesh_import/ply-nul-first-line >"$work/nul.obj"
bounded "a file starting \"ply\" then NULs, named .obj (assimp looped forever)" timeout 60 "$bin" scene import "$work/nul.obj" --classes "$work/map.json" --out "$work/s7"
body mesh_import/ply-ascii-list-count-past-its-type >"$work/bigcount.ply"
bounded "PLY whose face line's list count is 77777777 (assimp allocated 2 GiB)" timeout 60 "$bin" scene import "$work/bigcount.ply" --classes "$work/map.json" --out "$work/s14"
[[ -e $work/s14/scene.json ]] && fail "s14: a scene was written despite the error"
body mesh_import/glb-named-opengex-keywords >"$work/opengex.glb"
bounded "a .glb holding OpenGEX's keyword (assimp's OpenGEX parser read past its buffer)" timeout 60 "$bin" scene import "$work/opengex.glb" --classes "$work/map.json" --out "$work/s15"
body mesh_import/assimp-ply-leak >"$work/leak.ply"
bounded "PLY with a word for a number (assimp leaked)" timeout 60 "$bin" scene import "$work/leak.ply" --classes "$work/map.json" --out "$work/s8"
rm -rf "$work/plyscene" && cp -r "$work/scene" "$work/plyscene" && body mesh_import/ply-property-before-element >"$work/plyscene/scene.ply"
bounded "scene.ply with a property before any element (CGAL indexed an empty list)" timeout 60 "$bin" scene preview "$work/plyscene" --out "$work/prev.png"
body mesh_import/glb-json-chunk-4gib >"$work/bigchunk.glb"
bounded "glb whose JSON chunk claims 4 GiB (assimp allocated it)" timeout 60 "$bin" scene import "$work/bigchunk.glb" --classes "$work/map.json" --out "$work/s9"
rm -rf "$work/plyscene2" && cp -r "$work/scene" "$work/plyscene2" && body mesh_import/scene-ply-uchar-z >"$work/plyscene2/scene.ply"
bounded "scene.ply with a uchar z (CGAL called through a null pointer)" timeout 60 "$bin" scene preview "$work/plyscene2" --out "$work/prev2.png"
body mesh_import/obj-strtol-on-an-unterminated-buffer >"$work/unterminated.obj"
bounded "OBJ that assimp parses with strtol past its buffer (asan.supp)" timeout 60 "$bin" scene import "$work/unterminated.obj" --classes "$work/map.json" --out "$work/s12"
rm -rf "$work/plyscene3" && cp -r "$work/scene" "$work/plyscene3" && body mesh_import/scene-ply-edge-element >"$work/plyscene3/scene.ply"
bounded "scene.ply with an edge element (CGAL read an uninitialised flag)" timeout 60 "$bin" scene preview "$work/plyscene3" --out "$work/prev3.png"
body json_files/model-ntrees-wrong >"$work/ntrees.yml"
bounded "hinzmann model with a wrong tree count (OpenCV's message spans lines)" timeout 60 "$bin" detect --method hinzmann --model "$work/ntrees.yml" --dataset "$work/pole" --out "$work/o"
body json_files/model-length-error >"$work/lenerr.yml"
bounded "hinzmann model OpenCV's parser meets with std::length_error" timeout 60 "$bin" detect --method hinzmann --model "$work/lenerr.yml" --dataset "$work/pole" --out "$work/o"
printf '{"rules": [{"pattern": "ro\\n(of", "class": "Houses"}]}' >"$work/newline_map.json"
bounded "a class map whose bad pattern holds a line break (the message quotes it)" timeout 60 "$bin" scene import "$work/scene/scene.glb" --classes "$work/newline_map.json" --out "$work/s10"
printf '{"rules": [{"pattern": "a{7777777777777777777}", "class": "Houses"}]}' >"$work/huge_map.json"
bounded "a class map whose pattern repeats 7777777777777777777 times (libstdc++'s regex overflowed a long)" timeout 60 "$bin" scene import "$work/scene/scene.glb" --classes "$work/huge_map.json" --out "$work/s11"
if "$bin" dataset import-bag --help >/dev/null 2>&1; then  # built with ROS
  for b in header-length-2gib chunk-size-4gib index-offset-outside-chunk connection-field-past-its-header; do
    bounded "bag: $b (rosbag allocated or read past its buffer)" timeout 60 "$bin" dataset import-bag "$reg/bag_import/$b" \
      --depth-topic /depth --info-topic /camera_info --pose-frame camera --out "$work/bag_$b"
  done
  # A message whose array length exceeds the message (roscpp allocated what it claimed, up to 32 GiB): the message
  # is skipped, the rest of the flight imported, under the same limits.
  for b in camera-info-d-claims-2gib:3 image-data-claims-4gib:2 tf-claims-134-million-transforms:2; do
    limited timeout 60 "$bin" dataset import-bag "$reg/bag_import/${b%:*}" --depth-topic /depth --info-topic /camera_info \
      --pose-frame camera --out "$work/bag_${b%:*}"
    rc=$?
    if [[ $rc -eq 0 ]] && grep -q "^imported ${b#*:} frames" "$work/out.txt"; then
      pass "bag: ${b%:*} (roscpp allocated the length it read): $(cut -c1-160 "$work/out.txt")"
    else
      fail "bag: ${b%:*}: rc=$rc, expected ${b#*:} frames imported"
      head -n 5 "$work/out.txt" "$work/err.txt"
    fi
  done
fi
rm -rf "$work/overflow" && cp -r "$work/pole" "$work/overflow"
sed -i 's/"fx": 320.0/"fx": 1e7588/' "$work/overflow/dataset.json"
bounded "dataset.json with a number beyond double's range (nlohmann's out_of_range escaped)" timeout 60 "$bin" detect --dataset "$work/overflow" --out "$work/o"
variant hugepng "f = frames[0]['files']['rgb']; f.pop('bytes'); f.pop('sha256'); open(root + '/' + scene + '/' + f['path'], 'wb').write(open('$reg/dataset_images/png-claims-30000x30000', 'rb').read()[1:])"
bounded "an RGB PNG claiming 30000 x 30000 (OpenCV allocated it before the size check)" timeout 60 "$bin" detect --dataset "$work/hugepng" --out "$work/o"
variant hugeexr "f = frames[0]['files']['depth']; f.pop('bytes'); f.pop('sha256'); open(root + '/' + scene + '/' + f['path'], 'wb').write(open('$reg/dataset_images/exr-claims-30000x30000', 'rb').read()[1:])"
bounded "a depth EXR claiming 30000 x 30000" timeout 60 "$bin" detect --dataset "$work/hugeexr" --out "$work/o"
variant exrattr "f = frames[0]['files']['depth']; f.pop('bytes'); f.pop('sha256'); open(root + '/' + scene + '/' + f['path'], 'wb').write(open('$reg/dataset_images/exr-attribute-claims-2gib', 'rb').read()[1:])"
bounded "a depth EXR with an attribute claiming 2 GiB after its dataWindow (OpenEXR allocated it)" timeout 60 "$bin" detect --dataset "$work/exrattr" --out "$work/o"
finish
