#!/usr/bin/env bash
# The ROS 1 node against a real master (docs/onboard.md): roscore on a free port, autoland_detector started by
# the shipped launch file, `autoland ros play` on a rendered dataset, everything recorded by `rosbag record`.
#  - The node's last clusters (visualization_msgs/MarkerArray, read back with Python's rosbag) equal `autoland
#    detect` on the frames the node received: the recorded bag imported with `autoland dataset import-bag`.
#  - The round trip: the imported depth is the played depth byte for byte, the poses agree to 1e-12, and detect
#    on it finds what detect finds on the original dataset.
#  - With ~terrain_map the node publishes its landability grid and its heights;
#  - The node on odometry instead of TF gives the same clusters; bad parameters, a missing master and bad
#    bags are one line and a non-zero exit.
# Skips (exit 77, with the reason) where ROS 1 is not installed or autoland was built without it.
# Usage: ros_cli.sh AUTOLAND WORKDIR NODE_PACKAGE_DIR
set -u
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
package=${3:-}
py=/usr/bin/python3
skip() {
  echo "SKIP: $1"
  exit 77
}
command -v roscore >/dev/null || skip "ROS 1 is not installed (no roscore; scripts/install-deps.sh --tests installs it)"
command -v rosbag >/dev/null && command -v roslaunch >/dev/null || skip "rosbag or roslaunch is not installed"
$py -c 'import rosbag' 2>/dev/null || skip "Python's rosbag is not installed (python3-rosbag)"
"$bin" ros play --help >/dev/null 2>&1 || skip "this autoland was built without ROS (AUTOLAND_BUILD_ROS, ROS 1 found)"
[[ -x $package/lib/autoland/autoland_detector ]] || skip "the node is not built at $package"

port=$($py -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
# ROS_IP: every node advertises itself on loopback, whether or not the machine's host name resolves.
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$work/ros_home ROS_LOG_DIR=$work/ros_log
unset ROS_HOSTNAME
export ROS_PACKAGE_PATH=$package/share CMAKE_PREFIX_PATH=$package${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
}
trap cleanup EXIT

"$bin" dataset analytic --world mixed --out "$work/ds" >/dev/null || fail "dataset analytic"
frames=$(wc -l <"$work/ds/analytic-mixed/frames.jsonl")

roscore -p "$port" >"$work/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do rostopic list >/dev/null 2>&1 && break; sleep 0.2; done
rostopic list >/dev/null 2>&1 && pass "roscore on port $port" || { fail "roscore did not start"; cat "$work/roscore.log"; finish; exit 1; }

# run_flight NAME POSE_SOURCE: the node (by the launch file), a recorder, the player; leaves $work/NAME.bag.
run_flight() {
  local name=$1 pose=$2
  roslaunch --wait autoland autoland_detector.launch pose_source:="$pose" depth:=/depth info:=/camera_info odom:=/odom \
    __name:="launch_$name" >"$work/$name.launch.log" 2>&1 &
  local launch=$!
  pids+=("$launch")
  rosbag record -O "$work/$name.bag" /depth /camera_info /tf /odom /autoland_detector/clusters \
    /autoland_detector/candidates /autoland_detector/site /autoland_detector/timing __name:="rec_$name" \
    >"$work/$name.rec.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 100); do
    rosnode list 2>/dev/null | grep -q '^/autoland_detector$' && rosnode list 2>/dev/null | grep -q "^/rec_$name$" && break
    sleep 0.2
  done
  sleep 1  # the recorder's subscriptions to the node's topics
  if "$bin" ros play "$work/ds" --rate 4 --pose "$pose" --odom-topic /odom >"$work/$name.play.txt" 2>"$work/$name.play.err"; then
    pass "ros play ($pose): $(cat "$work/$name.play.txt")"
  else
    fail "ros play ($pose): $(cat "$work/$name.play.err")"
  fi
  sleep 2  # the last frame's outputs
  rosnode kill "/rec_$name" >/dev/null 2>&1
  rosnode kill /autoland_detector >/dev/null 2>&1
  wait "$launch" 2>/dev/null
  for _ in $(seq 50); do [[ -f $work/$name.bag && ! -f $work/$name.bag.active ]] && break; sleep 0.2; done
}

# compare_clusters BAG SITES_JSON: the node's last MarkerArray against a sites.json's clusters, exactly.
compare_clusters() {
  $py - "$1" "$2" "$frames" <<'PY'
import json, sys
import rosbag
bag, sites, frames = sys.argv[1], sys.argv[2], int(sys.argv[3])
last, timing = None, []
for topic, m, _ in rosbag.Bag(bag).read_messages(topics=['/autoland_detector/clusters', '/autoland_detector/timing']):
    if topic.endswith('clusters'):
        last = m
    else:
        timing.append({kv.key: float(kv.value) for kv in m.status[0].values})
if last is None or len(timing) != frames:
    sys.exit('the node answered %d of %d frames' % (len(timing), frames))
if timing[-1]['skipped_frames'] != 0:
    sys.exit('the node skipped %d frames' % timing[-1]['skipped_frames'])
markers = [x for x in last.markers if x.action == 0]
clusters = json.load(open(sites))['clusters']
if len(markers) != len(clusters):
    sys.exit('%d clusters from the node, %d from detect' % (len(markers), len(clusters)))
for i, (a, b) in enumerate(zip(markers, clusters)):
    score, members = a.text.split()
    p = [a.pose.position.x, a.pose.position.y, a.pose.position.z]
    if p != b['p_W'] or int(members) != len(b['members']) or abs(float(score) - b['score']) > 1e-12:
        sys.exit('cluster %d: node %s score %s members %s, detect %s score %r members %d' % (
            i, p, score, members, b['p_W'], b['score'], len(b['members'])))
    g = b['score']
print('%d clusters equal, %d frames, last frame %.2f ms detect + %.2f ms update' % (
    len(markers), frames, timing[-1]['detect_ms'], timing[-1]['update_ms']))
PY
}

run_flight tf tf
if "$bin" dataset import-bag "$work/tf.bag" --depth-topic /depth --info-topic /camera_info --pose-frame camera \
  --out "$work/imported" >"$work/import.txt" 2>"$work/import.err"; then
  pass "import-bag: $(cat "$work/import.txt")"
else
  fail "import-bag: $(cat "$work/import.err")"
fi
"$bin" dataset verify "$work/imported" >/dev/null && pass "the imported dataset verifies" || fail "dataset verify imported"
"$bin" detect --dataset "$work/imported" --out "$work/det_imported" >/dev/null || fail "detect on the imported dataset"
if out=$(compare_clusters "$work/tf.bag" "$work/det_imported/tf/sites.json" 2>&1); then
  pass "the node's clusters (TF) equal detect on the frames it received: $out"
else
  fail "node (TF) against detect: $out"
fi

# The round trip: depth byte for byte (the same EXR bytes have the same hash), poses to 1e-12.
if $py - "$work/ds/analytic-mixed/frames.jsonl" "$work/imported/tf/frames.jsonl" <<'PY'
import json, sys
a = [json.loads(l) for l in open(sys.argv[1])]
b = [json.loads(l) for l in open(sys.argv[2])]
assert len(a) == len(b), '%d frames played, %d imported' % (len(a), len(b))
for x, y in zip(a, b):
    assert x['files']['depth']['sha256'] == y['files']['depth']['sha256'], x['frame_id'] + ': depth differs'
    d = max(abs(p - q) for p, q in zip(x['T_W_C'], y['T_W_C']))
    assert d < 1e-12, '%s: pose differs by %g' % (x['frame_id'], d)
print('%d frames: depth byte for byte, poses within 1e-12' % len(a))
PY
then
  pass "the bag round-trips"
else
  fail "the bag does not round-trip"
fi
"$bin" detect --dataset "$work/ds" --out "$work/det_original" >/dev/null || fail "detect on the original"
if $py - "$work/det_original/analytic-mixed/sites.json" "$work/det_imported/tf/sites.json" <<'PY'
import json, sys
a, b = (json.load(open(p))['clusters'] for p in sys.argv[1:3])
assert abs(len(a) - len(b)) <= 1, '%d clusters against %d' % (len(a), len(b))
worst = max(min(sum((p - q) ** 2 for p, q in zip(x['p_W'], y['p_W'])) ** 0.5 for y in b) for x in a[:10])
assert worst < 0.05, 'a top-10 cluster moved by %g m' % worst
print('%d and %d clusters; the top 10 within %.2g m' % (len(a), len(b), worst))
PY
then
  pass "detect on the imported flight finds what it finds on the dataset"
else
  fail "detect on the imported flight"
fi

run_flight odom odometry
if out=$(compare_clusters "$work/odom.bag" "$work/det_imported/tf/sites.json" 2>&1); then
  pass "the node on odometry gives the same clusters: $out"
else
  fail "node (odometry): $out"
fi

# The terrain map in the node (~terrain_map): its landability grid and its heights reach a subscriber.
"$package/lib/autoland/autoland_detector" _terrain_map:=true __name:=autoland_map >"$work/map.node.log" 2>&1 &
map_node=$!
pids+=("$map_node")
rosbag record -O "$work/map.bag" /autoland_map/terrain_landability /autoland_map/terrain_heights __name:=rec_map \
  >"$work/map.rec.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  rosnode list 2>/dev/null | grep -q '^/autoland_map$' && rosnode list 2>/dev/null | grep -q '^/rec_map$' && break
  sleep 0.2
done
sleep 1
"$bin" ros play "$work/ds" --rate 4 >"$work/map.play.txt" 2>"$work/map.play.err" || fail "ros play (terrain map): $(cat "$work/map.play.err")"
sleep 2
rosnode kill /rec_map >/dev/null 2>&1
rosnode kill /autoland_map >/dev/null 2>&1
wait "$map_node" 2>/dev/null
for _ in $(seq 50); do [[ -f $work/map.bag && ! -f $work/map.bag.active ]] && break; sleep 0.2; done
if out=$($py - "$work/map.bag" 2>&1 <<'PY'
import sys, rosbag
grids = clouds = 0
safe = points = 0
for topic, m, _ in rosbag.Bag(sys.argv[1]).read_messages():
    if topic.endswith('terrain_landability'):
        grids += 1
        assert len(m.data) == m.info.width * m.info.height, 'grid size'
        assert set(m.data) <= {-1, 0, 50, 100}, 'grid values %s' % sorted(set(m.data))
        safe = max(safe, sum(1 for v in m.data if v == 0))
    else:
        clouds += 1
        assert [f.name for f in m.fields] == ['x', 'y', 'z', 'variance'], 'cloud fields'
        points = max(points, m.width * m.height)
assert grids > 0 and clouds > 0, '%d grids, %d clouds' % (grids, clouds)
assert safe > 0 and points > 0, 'no resolved-safe cell (%d) or no point (%d)' % (safe, points)
print('%d landability grids (up to %d resolved-safe cells), %d height clouds (up to %d points)' % (grids, safe, clouds, points))
PY
); then
  pass "the node's terrain map: $out"
else
  fail "the node's terrain map: $out"
fi

# Bad input: one line, non-zero exit.
one_line_error "node: lost-link without a remote station" \
  timeout 20 "$package/lib/autoland/autoland_detector" _situation:=lost-link __name:=bad1
one_line_error "node: an unknown pose source" timeout 20 "$package/lib/autoland/autoland_detector" _pose_source:=gps __name:=bad2
rosparam set /bad3/weights "[0.5, 0.5, 0.5, 0.5]"  # a list: roscpp reads _name:=value arguments as scalars only
one_line_error "node: weights that do not sum to 1" timeout 20 "$package/lib/autoland/autoland_detector" __name:=bad3
grep -q "sum to 1" "$work/err.txt" || fail "the weights' error does not name their sum"
one_line_error "import-bag: no such bag" "$bin" dataset import-bag "$work/none.bag" --depth-topic /depth --info-topic /camera_info \
  --pose-frame camera --out "$work/x1"
head -c 5000 "$work/tf.bag" >"$work/torn.bag"
one_line_error "import-bag: a torn bag" "$bin" dataset import-bag "$work/torn.bag" --depth-topic /depth --info-topic /camera_info \
  --pose-frame camera --out "$work/x2"
one_line_error "import-bag: a topic the bag does not have" "$bin" dataset import-bag "$work/tf.bag" --depth-topic /zed/depth \
  --info-topic /camera_info --pose-frame camera --out "$work/x3"
one_line_error "import-bag: a frame the TF does not have" "$bin" dataset import-bag "$work/tf.bag" --depth-topic /depth \
  --info-topic /camera_info --pose-frame zed_left --out "$work/x4"
one_line_error "eval on an imported flight: no truth without the site's mesh" "$bin" eval --dataset "$work/imported" --methods mittal \
  --out "$work/x5"
grep -q "scene.ply" "$work/err.txt" && grep -q -- "--scenes" "$work/err.txt" || fail "eval's error does not name the mesh and --scenes"
one_line_error "play: an absurd rate" "$bin" ros play "$work/ds" --rate 0
cleanup
pids=()
one_line_error "play: no master" timeout 60 "$bin" ros play "$work/ds" --wait 0
finish
