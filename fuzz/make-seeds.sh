#!/usr/bin/env bash
# Writes the fuzz targets' seed corpora (fuzz/corpus/<target>/) from files other programs wrote: the autoland
# program's own outputs (a rendered and an analytic dataset, scene files, sites, a golden file, a params file, a
# hinzmann model), meshes written by hand from the PLY, OBJ, STL and glTF specifications, and bags written by
# Python's rosbag. Run once when a reader's format changes; the corpora are kept in the repository.
# Usage: fuzz/make-seeds.sh AUTOLAND   (the dev build's program, e.g. build/dev/tools/autoland)
# The bags need python3-rosbag, python3-sensor-msgs and python3-tf2-msgs (apt-get).
set -euo pipefail
bin=$(realpath "$1")
cd "$(dirname "$0")"
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
sep=$'\n--autoland-fuzz-part--\n'  # support.hpp's kSeparator
for d in dataset_manifest dataset_images json_files mesh_import survey_import bag_import; do rm -rf "corpus/$d" && mkdir -p "corpus/$d"; done

# Small inputs fuzz fast: a 64 x 48 camera (fuzz_dataset_images.cpp's intrinsics), two frames, a small scene.
"$bin" scene generate --preset city-block --size 30 --seed 3 --out "$t/scene" >/dev/null
"$bin" render --scene "$t/scene" --positions 1 --scene-id s --stereo model --force --intrinsics 64,48,32,32,32,24 \
  --out "$t/render" >/dev/null
"$bin" dataset analytic --world pole --out "$t/pole" >/dev/null
"$bin" detect --dataset "$t/render" --max-frames 2 --out "$t/det" >/dev/null
"$bin" eval regress --golden "$t/golden.json" --sites "$t/det/s/sites.json" --update >/dev/null
"$bin" tune --dataset "$t/pole" --method park --out "$t/params.json" >/dev/null
"$bin" dataset analytic --world mixed --out "$t/mixed" >/dev/null
"$bin" train hinzmann --dataset "$t/mixed" --max-frames 1 --out "$t/model.yml" >/dev/null

# dataset_manifest: dataset.json, the separator, the first frames of frames.jsonl.
{ cat "$t/render/dataset.json"; printf '%s' "$sep"; head -n 2 "$t/render/s/frames.jsonl"; } >corpus/dataset_manifest/rendered
{ cat "$t/pole/dataset.json"; printf '%s' "$sep"; head -n 2 "$t/pole/analytic-pole/frames.jsonl"; } >corpus/dataset_manifest/analytic

# dataset_images: one byte choosing the file (fuzz_dataset_images.cpp's slots), then the file.
f=$(head -n 1 "$t/render/s/frames.jsonl")
file_of() { python3 -c 'import json, sys; print(json.loads(sys.argv[1])["files"][sys.argv[2]]["path"])' "$f" "$1"; }
slot=0
for m in depth depth_png depth_stereo rgb semantic rgb_right; do
  { printf "\\x$(printf %02x $slot)"; cat "$t/render/s/$(file_of $m)"; } >"corpus/dataset_images/$m"
  slot=$((slot + 1))
done

# json_files: one byte choosing the reader (fuzz_json_files.cpp), then the file.
put() { { printf "\\x$(printf %02x "$1")"; cat "$2"; } >"corpus/json_files/$3"; }
put 0 "$t/scene/scene.json" scene.json
put 1 "$t/det/s/sites.json" sites.json
put 2 "$t/det/s/sites.json" sites-regress.json
put 3 "$t/golden.json" golden.json
put 4 "$t/params.json" params.json
printf '{"rules": [{"pattern": "roof|wall", "class": "Houses"}, {"pattern": "^tree", "class": "Trees"}], "default": "Terrain"}\n' >"$t/classes.json"
put 5 "$t/classes.json" classes.json
put 6 "$t/model.yml" model.yml

# mesh_import: one byte choosing the format (fuzz_mesh_import.cpp), then the file, written by hand.
python3 - "$t" <<'PY'
import json, struct, base64, sys
t = sys.argv[1]
out = 'corpus/mesh_import/'
def put(slot, name, data):
    open(out + name, 'wb').write(bytes([slot]) + data)
verts = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 1)]
faces = [(0, 1, 2), (0, 2, 3)]
ply = 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n' \
      'element face 2\nproperty list uchar int vertex_indices\nend_header\n'
ply += ''.join('%g %g %g\n' % v for v in verts) + ''.join('3 %d %d %d\n' % f for f in faces)
put(0, 'ascii.ply', ply.encode())
head = b'ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n' \
       b'element face 2\nproperty list uchar int vertex_indices\nend_header\n'
body = b''.join(struct.pack('<3f', *v) for v in verts) + b''.join(struct.pack('<B3i', 3, *f) for f in faces)
put(0, 'binary.ply', head + body)
# glTF 2.0: one mesh, positions and indices in one buffer.
pos = b''.join(struct.pack('<3f', *v) for v in verts)
idx = b''.join(struct.pack('<3H', *f) for f in faces)
blob = pos + idx + b'\0' * ((4 - len(idx) % 4) % 4)
def gltf(uri):
    g = {'asset': {'version': '2.0'}, 'scene': 0, 'scenes': [{'nodes': [0]}], 'nodes': [{'mesh': 0, 'name': 'roof'}],
         'meshes': [{'name': 'roof', 'primitives': [{'attributes': {'POSITION': 0}, 'indices': 1}]}],
         'buffers': [{'byteLength': len(blob)} | ({'uri': uri} if uri else {})],
         'bufferViews': [{'buffer': 0, 'byteOffset': 0, 'byteLength': len(pos)},
                         {'buffer': 0, 'byteOffset': len(pos), 'byteLength': len(idx)}],
         'accessors': [{'bufferView': 0, 'componentType': 5126, 'count': 4, 'type': 'VEC3', 'min': [0, 0, 0], 'max': [1, 1, 1]},
                       {'bufferView': 1, 'componentType': 5123, 'count': 6, 'type': 'SCALAR'}]}
    return json.dumps(g).encode()
put(2, 'embedded.gltf', gltf('data:application/octet-stream;base64,' + base64.b64encode(blob).decode()))
j = gltf(None)
j += b' ' * ((4 - len(j) % 4) % 4)
glb = struct.pack('<I', len(j)) + b'JSON' + j + struct.pack('<I', len(blob)) + b'BIN\0' + blob
put(1, 'triangle.glb', b'glTF' + struct.pack('<II', 2, 12 + len(glb)) + glb)
obj = 'o roof\n' + ''.join('v %g %g %g\n' % v for v in verts) + ''.join('f %d %d %d\n' % tuple(i + 1 for i in f) for f in faces)
put(3, 'two.obj', obj.encode())
stl = 'solid roof\n' + ''.join('facet normal 0 0 1\nouter loop\n' + ''.join('vertex %g %g %g\n' % verts[i] for i in f) +
                               'endloop\nendfacet\n' for f in faces) + 'endsolid roof\n'
put(4, 'two.stl', stl.encode())
PY
# autoland's own scene.ply and scene.glb, of the two triangles imported.
tail -c +2 corpus/mesh_import/two.obj >"$t/two.obj"
"$bin" scene import "$t/two.obj" --classes "$t/classes.json" --out "$t/two" >/dev/null
{ printf '\x05'; cat "$t/two/scene.ply"; } >corpus/mesh_import/scene.ply
{ printf '\x01'; cat "$t/two/scene.glb"; } >corpus/mesh_import/scene.glb
# A textured quad as assimp's exporter writes it, its 5 x 3 PNG inside the glb (-embtex): the texture path of a mesh.
mkdir -p "$t/textured"
printf 'newmtl ground\nKd 1 1 1\nmap_Kd ground.png\n' >"$t/textured/site.mtl"
printf 'mtllib site.mtl\no ground\nv 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl ground\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n' \
  >"$t/textured/site.obj"
python3 -c "import sys, zlib, struct
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
raw = b''.join(b'\\0' + bytes((40 * x + 30 * y) % 256 for x in range(15)) for y in range(3))
open(sys.argv[1], 'wb').write(b'\\x89PNG\\r\\n\\x1a\\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 5, 3, 8, 2, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))" \
  "$t/textured/ground.png"
(cd "$t/textured" && assimp export site.obj textured.glb -fglb2 -embtex >/dev/null)
{ printf '\x01'; cat "$t/textured/textured.glb"; } >corpus/mesh_import/textured.glb

# survey_import: a byte choosing the reader (0 LAS, 1 raster), then the file. LAS files: the real warsaw_small.las
# (LASzip's writer) cut to its first 40 points, and LAS 1.4 point format 6 and 8 files with an OGC WKT record in US
# survey feet, written by hand from the specification. Rasters: small GeoTIFFs written by gdal_translate (metres with
# nodata, US survey feet, bytes).
python3 - ../test/data/real/warsaw_small.las <<'PY'
import struct, sys
out = 'corpus/survey_import/'
b = bytearray(open(sys.argv[1], 'rb').read())
offset, length = struct.unpack_from('<I', b, 96)[0], struct.unpack_from('<H', b, 105)[0]
struct.pack_into('<I', b, 107, 40)
open(out + 'warsaw-40.las', 'wb').write(b'\x00' + bytes(b[:offset + 40 * length]))
wkt = b'PROJCS["ft",GEOGCS["g",UNIT["degree",0.0174532925199433]],UNIT["US survey foot",0.304800609601219]]\0'
for fmt, size in ((6, 30), (8, 38)):
    h = bytearray(375)
    h[0:4] = b'LASF'
    h[24], h[25] = 1, 4
    vlr = bytearray(54)
    vlr[2:17] = b'LASF_Projection'
    struct.pack_into('<HH', vlr, 18, 2112, len(wkt))
    vlr += wkt
    struct.pack_into('<HII', h, 94, 375, 375 + len(vlr), 1)
    struct.pack_into('<BH', h, 104, fmt, size)
    struct.pack_into('<3d3d', h, 131, 0.01, 0.01, 0.01, 100.0, 200.0, 0.0)
    pts = bytearray()
    for i in range(6):
        for j in range(6):
            p = bytearray(size)
            struct.pack_into('<3i', p, 0, 100 * i, 100 * j, 50 + (300 if 2 <= i < 4 and 2 <= j < 4 else 0))
            p[14] = 0x11
            p[16] = 6 if 2 <= i < 4 and 2 <= j < 4 else 2
            pts += p
    struct.pack_into('<Q', h, 247, 36)
    open(out + 'format%d.las' % fmt, 'wb').write(b'\x00' + bytes(h + vlr + pts))
PY
printf 'ncols 6\nnrows 5\nxllcorner 1000\nyllcorner 2000\ncellsize 0.5\nNODATA_value -9999\n' >"$t/dsm.asc"
for row in 1 2 3 4 5; do echo "10 10 -9999 13 13 10" >>"$t/dsm.asc"; done
gdal_translate -q -of GTiff -a_srs EPSG:32633 "$t/dsm.asc" "$t/metres.tif"
gdal_translate -q -of GTiff -a_srs EPSG:2903 "$t/dsm.asc" "$t/feet.tif"
gdal_translate -q -of GTiff -ot Byte "$t/dsm.asc" "$t/bytes.tif"
for f in metres feet bytes; do { printf '\x01'; cat "$t/$f.tif"; } >"corpus/survey_import/$f.tif"; done

# bag_import: three bags of three 32 x 24 frames with TF, written by Python's rosbag: uncompressed, bz2 and lz4.
/usr/bin/python3 - <<'PY'
import rosbag, rospy, struct
from sensor_msgs.msg import Image, CameraInfo
from geometry_msgs.msg import TransformStamped
from tf2_msgs.msg import TFMessage
def write(path, compression):
    with rosbag.Bag(path, 'w', compression=compression) as bag:
        for i in range(3):
            stamp = rospy.Time(100 + i)
            tf = TransformStamped()
            tf.header.stamp, tf.header.frame_id, tf.child_frame_id = stamp, 'world', 'camera'
            tf.transform.translation.z, tf.transform.rotation.x = 10.0, 1.0
            bag.write('/tf', TFMessage([tf]), stamp)
            info = CameraInfo()
            info.header.stamp, info.header.frame_id, info.width, info.height = stamp, 'camera', 32, 24
            info.K = [16, 0, 16, 0, 16, 12, 0, 0, 1]
            bag.write('/camera_info', info, stamp)
            img = Image()
            img.header = info.header
            img.height, img.width, img.encoding, img.step = 24, 32, '32FC1', 32 * 4
            img.data = struct.pack('<768f', *([10.0 - 0.01 * i] * 768))
            bag.write('/depth', img, stamp)
write('corpus/bag_import/flight.bag', 'none')
write('corpus/bag_import/flight_bz2.bag', 'bz2')
write('corpus/bag_import/flight_lz4.bag', 'lz4')
PY
ls corpus/* | head -50
du -sh corpus/*
