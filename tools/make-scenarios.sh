#!/usr/bin/env bash
# Makes bevsim's scenario library with SUMO's own tools (netgenerate, netconvert, randomTrips).
#
#   tools/make-scenarios.sh library             # the bundled library under scenarios/ (committed)
#   tools/make-scenarios.sh family DIR SEED N   # N random networks + traffic under DIR, from SEED
#   tools/make-scenarios.sh paper4 DIR SEED N   # N of the paper's four prediction scenarios, checks included
#   tools/make-scenarios.sh osm DIR SEED N [OSMDIR]  # N scenarios on real OpenStreetMap networks
#   tools/make-scenarios.sh osm-extract IN.osm[.gz|.bz2] OUT.osm.xz  # road-only OSM extract to ship
#
# The library holds: a signalized 4-way intersection with crosswalks and pedestrians, a 3x3
# signalized grid, a dense 3-lane straight road, and a red-light queue (the ego approaches a
# queue stopped at a red light). The family is for training data: each member is a random
# network (netgenerate --rand) with random trips, a scenario YAML per member, and a suite.
# The osm set imports every OSMDIR/*.osm.xz (default scenarios/osm, see its README for the data
# and its licence, ODbL) with netconvert and gives member i the map i mod (number of maps) with
# its own random traffic; osm-extract makes such an extract from a raw OSM download.
# Everything is deterministic for a given seed (and SUMO version).
set -euo pipefail
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
export PYTHONPATH=$SUMO_HOME/tools${PYTHONPATH:+:$PYTHONPATH}
here=$(cd "$(dirname "$0")/.." && pwd)
random_trips="python3 $SUMO_HOME/tools/randomTrips.py"

finish_net() {  # adds sidewalks and crossings to a generated net, in place
  netconvert -s "$1" --sidewalks.guess --crossings.guess --no-turnarounds true -o "$1" --no-warnings >/dev/null
}

trips() {  # trips NET OUT SEED PERIOD END PREFIX [extra randomTrips args...]
  local net=$1 out=$2 seed=$3 period=$4 end=$5 prefix=$6
  shift 6
  $random_trips -n "$net" -o "$out" --seed "$seed" -b 0 -e "$end" -p "$period" --prefix "$prefix" \
    --fringe-factor 10 --min-distance 150 \
    --trip-attributes 'departLane="best" departSpeed="max"' "$@" >/dev/null
  rm -f "${out%.xml}.rou.xml" "${out%.xml}.rou.alt.xml"
}

peds() {  # peds NET OUT SEED PERIOD END
  $random_trips -n "$1" -o "$2" --seed "$3" -b 0 -e "$5" -p "$4" --prefix ped --pedestrians \
    --min-distance 50 >/dev/null
}

# A straight road of two edges (one a way) with traffic that runs the length of its own edge.
straight_road() {  # straight_road NET TRIPS LENGTH LANES SPEED SEED PERIOD
  netgenerate --grid --grid.x-number=2 --grid.y-number=1 --grid.x-length="$3" -L "$4" -S "$5" \
    --no-turnarounds true -o "$1" >/dev/null
  trips "$1" "$2" "$6" "$7" 600 veh --allow-fringe --min-distance 0
  # Both edges are dead ends at both nodes: every trip runs the length of its own edge.
  sed -i -E 's/from="([^"]+)" to="[^"]+"/from="\1" to="\1"/' "$2"
}

library() {
  local s=$here/scenarios
  # 1. Signalized 4-way intersection, 2 lanes per direction, sidewalks and crosswalks.
  mkdir -p "$s/intersection"
  netgenerate --grid --grid.x-number=1 --grid.y-number=1 --grid.attach-length=150 -L 2 \
    --tls.set=A0 --no-turnarounds true -o "$s/intersection/intersection.net.xml" >/dev/null
  finish_net "$s/intersection/intersection.net.xml"
  trips "$s/intersection/intersection.net.xml" "$s/intersection/vehicles.trips.xml" 11 1.2 400 veh
  peds "$s/intersection/intersection.net.xml" "$s/intersection/pedestrians.trips.xml" 12 4 400

  # 2. 3x3 signalized grid, 200 m blocks.
  mkdir -p "$s/grid3"
  netgenerate --grid --grid.number=3 --grid.length=200 --grid.attach-length=100 -L 2 \
    --tls.guess true --no-turnarounds true -o "$s/grid3/grid3.net.xml" >/dev/null
  finish_net "$s/grid3/grid3.net.xml"
  trips "$s/grid3/grid3.net.xml" "$s/grid3/vehicles.trips.xml" 21 0.8 600 veh
  peds "$s/grid3/grid3.net.xml" "$s/grid3/pedestrians.trips.xml" 22 6 600

  # 3. Multi-lane straight road (1.5 km, 3 lanes each way) with dense traffic.
  mkdir -p "$s/highway"
  straight_road "$s/highway/highway.net.xml" "$s/highway/vehicles.trips.xml" 1500 3 27.8 31 0.5

  # 4. Red-light queue: the intersection network; a queue forms on the west approach, which is red
  #    for the first 42 s, and the ego arrives from the west at speed.
  mkdir -p "$s/redlight_queue"
  cp "$s/intersection/intersection.net.xml" "$s/redlight_queue/redlight_queue.net.xml"
  {
    echo '<routes>'
    for i in 0 1 2 3 4 5; do
      echo "    <trip id=\"queue$i\" depart=\"$((i / 2)).00\" from=\"left0A0\" to=\"A0right0\" departLane=\"$((1 + i % 2))\" departSpeed=\"max\"/>"
    done
    echo '    <trip id="ego" depart="6.00" from="left0A0" to="A0right0" departLane="1" departSpeed="max"/>'
    echo '</routes>'
  } >"$s/redlight_queue/queue.trips.xml"

  # 5. The paper's four prediction scenarios, with their checks (scenarios/suites/paper4.yaml).
  paper4 "$s/paper4" 1 4
  rm "$s/paper4/suite.yaml"
}

family() {  # family DIR SEED N
  local dir=$1 seed=$2 n=$3
  mkdir -p "$dir"
  local suite=$dir/suite.yaml
  echo "# generated by tools/make-scenarios.sh family $dir $seed $n" >"$suite"
  echo "name: family-$seed" >>"$suite"
  echo "scenarios:" >>"$suite"
  for ((i = 0; i < n; i++)); do
    local k=$((seed * 1000 + i)) name
    name=$(printf "family%d-%03d" "$seed" "$i")
    mkdir -p "$dir/$name"
    local lanes=$((1 + k % 3))
    netgenerate --rand --seed "$k" --rand.iterations 60 --rand.grid -L "$lanes" --tls.guess true \
      --no-turnarounds true --rand.min-distance 80 --rand.max-distance 220 \
      -o "$dir/$name/$name.net.xml" >/dev/null
    finish_net "$dir/$name/$name.net.xml"
    # --validate drops trips between edges that the random network does not connect.
    trips "$dir/$name/$name.net.xml" "$dir/$name/vehicles.trips.xml" "$k" 0.7 900 veh --validate \
      -r "$dir/$name/vehicles.trips.rou.xml"
    cat >"$dir/$name/$name.yaml" <<YAML
name: $name
network: $name.net.xml
routes: [vehicles.trips.xml]
duration_s: 120
seed: $k
ego:
  id: veh10
sumo_args: [--ignore-route-errors, "true"]
YAML
    echo "  - $name/$name.yaml" >>"$suite"
  done
  echo "seeds: [$seed]" >>"$suite"
}

# A signal program for junction A0 of a netgenerate 1x1 grid (additional file, programID
# paper4): the west approach (edge left0A0) sees red for RED s from t = 0 (the last 3 s yellow
# for the north-south lanes), then green for GREEN s, then yellow 3 s, and the cycle repeats.
# The states are the ones netconvert made (a phase where the west approach is red, one where it
# is green, and their yellows), only their order and durations are set.
signal_program() {  # signal_program NET OUT RED GREEN
  python3 - "$@" <<'PY'
import sys, xml.etree.ElementTree as ET
net, out, red, green = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
root = ET.parse(net).getroot()
west = {int(c.get("linkIndex")) for c in root.iter("connection")
        if c.get("from") == "left0A0" and c.get("tl") == "A0" and c.get("linkIndex")}
phases = [p.get("state") for p in root.find("tlLogic[@id='A0']").iter("phase")]
go = lambda s: any(s[i] in "Gg" for i in west)
amber = lambda s: any(s[i] == "y" for i in west)
west_green = next(s for s in phases if go(s))
west_yellow = next(s for s in phases if amber(s))
others_green = next(s for s in phases if not go(s) and not amber(s) and "y" not in s)
others_yellow = next(s for s in phases if "y" in s and not amber(s))
program = [(others_green, red - 3), (others_yellow, 3), (west_green, green), (west_yellow, 3)]
with open(out, "w") as f:
    f.write('<additional>\n    <tlLogic id="A0" type="static" programID="paper4" offset="0">\n')
    for state, duration in program:
        f.write('        <phase duration="%g" state="%s"/>\n' % (duration, state))
    f.write('    </tlLogic>\n</additional>\n')
PY
}

# The paper's four driving-scenario prediction cases, each with its behaviour checks (the bounds
# are documented in scenarios/paper4/README.md). Member i is of kind i mod 4; its network, speed
# limit, signal timing and traffic come from SEED * 1000 + i:
#   0 red_stop       the ego reaches a red light and must stop before the line
#   1 green_crossing the ego reaches a busy junction on green and must cross it
#   2 busy_road      a straight multi-lane road with dense traffic: drive on as fast as allowed
#   3 red_to_green   the ego waits at red; the light turns green and it must start promptly
paper4() {  # paper4 DIR SEED N
  local dir=$1 seed=$2 n=$3
  mkdir -p "$dir"
  local suite=$dir/suite.yaml
  {
    echo "# generated by tools/make-scenarios.sh paper4 $dir $seed $n"
    echo "name: paper4-$seed"
    echo "scenarios:"
  } >"$suite"
  local kinds=(red_stop green_crossing busy_road red_to_green)
  for ((i = 0; i < n; i++)); do
    local k=$((seed * 1000 + i)) kind=$((i % 4))
    local name
    name=$(printf "%s-%d-%03d" "${kinds[$kind]}" "$seed" "$i")
    mkdir -p "$dir/$name"
    local net=$dir/$name/$name.net.xml
    if [ "$kind" -eq 2 ]; then
      local length=$((1000 + (k % 5) * 250)) lanes=$((2 + k % 3)) speed
      speed=$(awk -v k="$k" 'BEGIN { printf "%.2f", 22.22 + (k % 4) * 2.78 }')
      straight_road "$net" "$dir/$name/vehicles.trips.xml" "$length" "$lanes" "$speed" "$k" "0.$((3 + k % 3))"
      cat >"$dir/$name/$name.yaml" <<YAML
# busy_road: $length m straight, $lanes lanes each way at $speed m/s, dense traffic.
name: $name
network: $name.net.xml
routes: [vehicles.trips.xml]
duration_s: 30
seed: $k
ego:
  route: [A0B0]
  depart_s: 30
checks:
  mean_speed_ratio: {min: 0.5}
  collisions: {max: 0}
YAML
    else
      local approach=$((120 + (k * 37) % 130)) lanes=$((1 + k % 3)) speed
      speed=$(awk -v k="$k" 'BEGIN { printf "%.2f", 11.11 + (k % 3) * 2.78 }')
      netgenerate --grid --grid.x-number=1 --grid.y-number=1 --grid.attach-length=$approach -L $lanes -S "$speed" \
        --tls.set=A0 --no-turnarounds true -o "$net" >/dev/null
      finish_net "$net"
      # T: s from the ego's departure (at the speed limit) to the junction.
      local travel
      travel=$(awk -v a="$approach" -v v="$speed" 'BEGIN { printf "%d", a / v + 0.999 }')
      local red green depart duration checks period
      case $kind in
        0) depart=5; red=$((depart + travel + 25)); green=30; duration=$((travel + 15)); period=2
           checks="  red_light: {max: 0}
  progress: {min: $((approach / 2))}" ;;
        1) depart=6; red=5; green=$((travel + 40)); duration=$((travel + 20)); period=0.5
           checks="  junction_crossed_s: {max: $((travel * 3 / 2 + 10))}
  red_light: {max: 0}" ;;
        3) depart=5; red=$((depart + travel + 8)); green=40; duration=$((travel + 25)); period=2
           checks="  start_delay_s: {max: 3}
  red_light: {max: 0}" ;;
      esac
      signal_program "$net" "$dir/$name/signals.add.xml" "$red" "$green"
      trips "$net" "$dir/$name/vehicles.trips.xml" "$k" "$period" 400 veh
      peds "$net" "$dir/$name/pedestrians.trips.xml" "$((k + 1))" 4 400
      cat >"$dir/$name/$name.yaml" <<YAML
# ${kinds[$kind]}: a signalized junction, $approach m approaches, $lanes lane(s) each way at $speed m/s;
# the west approach is red for the first $red s of SUMO time, then green for $green s.
name: $name
network: $name.net.xml
routes: [vehicles.trips.xml, pedestrians.trips.xml]
additional: [signals.add.xml]
duration_s: $duration
seed: $k
ego:
  from: left0A0
  to: A0right0
  depart_s: $depart
checks:
$checks
YAML
    fi
    echo "  - $name/$name.yaml" >>"$suite"
  done
  echo "seeds: [$seed]" >>"$suite"
}

# netconvert options for OpenStreetMap imports (passenger-car networks).
osm_netconvert_opts=(--geometry.remove --ramps.guess --junctions.join --tls.guess-signals --tls.discard-simple
  --tls.join --remove-edges.isolated --keep-edges.by-vclass passenger --no-turnarounds true --no-warnings true)

osm() {  # osm DIR SEED N [OSMDIR]
  local dir=$1 seed=$2 n=$3 osmdir=${4:-$here/scenarios/osm}
  local maps=()
  for f in "$osmdir"/*.osm.xz; do [ -e "$f" ] && maps+=("$f"); done
  [ ${#maps[@]} -gt 0 ] || { echo "$0: no *.osm.xz in $osmdir" >&2; exit 1; }
  mkdir -p "$dir/nets"
  for f in "${maps[@]}"; do  # one network per map, shared by the members that use it
    local m
    m=$(basename "$f" .osm.xz)
    xz -dc "$f" >"$dir/nets/$m.osm"
    netconvert --osm-files "$dir/nets/$m.osm" "${osm_netconvert_opts[@]}" -o "$dir/nets/$m.net.xml" >/dev/null
    rm -f "$dir/nets/$m.osm"
  done
  local suite=$dir/suite.yaml
  echo "# generated by tools/make-scenarios.sh osm $dir $seed $n" >"$suite"
  echo "name: osm-$seed" >>"$suite"
  echo "scenarios:" >>"$suite"
  for ((i = 0; i < n; i++)); do
    local k=$((seed * 1000 + i)) name m ego
    m=$(basename "${maps[$((i % ${#maps[@]}))]}" .osm.xz)
    name=$(printf "osm%d-%03d-%s" "$seed" "$i" "$m")
    mkdir -p "$dir/$name"
    # --validate drops trips between edges that the network does not connect.
    $random_trips -n "$dir/nets/$m.net.xml" -o "$dir/$name/vehicles.trips.xml" --seed "$k" -b 0 -e 900 \
      --insertion-density 40 --prefix veh --fringe-factor 10 --min-distance 200 --validate \
      --vehicle-class passenger --trip-attributes 'departLane="best" departSpeed="max"' \
      -r "$dir/$name/vehicles.trips.rou.xml" >/dev/null
    rm -f "$dir/$name/vehicles.trips.rou.xml" "$dir/$name/vehicles.trips.rou.alt.xml"
    # The ego is the first trip that departs after 20 s (validation leaves gaps in the ids).
    ego=$(sed -nE 's/.*<trip id="([^"]+)".* depart="([0-9.]+)".*/\2 \1/p' "$dir/$name/vehicles.trips.xml" |
      awk '$1 >= 20 && !found { print $2; found = 1 }')  # reads to the end: no SIGPIPE under pipefail
    [ -n "$ego" ] || { echo "$0: $name: no trip departs after 20 s" >&2; exit 1; }
    cat >"$dir/$name/$name.yaml" <<YAML
name: $name
network: ../nets/$m.net.xml
routes: [vehicles.trips.xml]
duration_s: 120
seed: $k
ego:
  id: $ego
sumo_args: [--ignore-route-errors, "true"]
YAML
    echo "  - $name/$name.yaml" >>"$suite"
  done
  echo "seeds: [$seed]" >>"$suite"
}

osm_extract() {  # osm_extract IN OUT.osm.xz: keeps the roads a passenger-car network needs
  local tmp
  tmp=$(mktemp)
  python3 - "$1" "$tmp" <<'PY'
"""Reduce an OSM XML extract to the roads netconvert needs for a passenger-car network.

Keeps ways tagged highway=<road class> (no footways, paths, cycleways, steps, areas), the nodes
they reference (with their traffic-signal/crossing tags) and turn restrictions between kept ways;
drops metadata (user, uid, timestamp, changeset, version) and all other tags. The output is sorted
by id, so it diffs and compresses well. It is a Derivative Database of OpenStreetMap (ODbL 1.0).
"""
import bz2, gzip, sys
import xml.etree.ElementTree as ET
ROADS = {"motorway", "motorway_link", "trunk", "trunk_link", "primary", "primary_link", "secondary",
         "secondary_link", "tertiary", "tertiary_link", "unclassified", "residential", "living_street",
         "service", "road"}
WAY_TAGS = {"highway", "lanes", "lanes:forward", "lanes:backward", "oneway", "junction", "maxspeed",
            "maxspeed:forward", "maxspeed:backward", "access", "motor_vehicle", "motorcar", "vehicle",
            "turn:lanes", "turn:lanes:forward", "turn:lanes:backward", "service", "area", "layer", "bridge",
            "tunnel", "name", "ref", "width", "change:lanes", "psv", "bus", "lanes:psv", "lanes:bus",
            "busway", "railway", "sidewalk", "cycleway"}
NODE_TAGS = {"highway", "crossing", "traffic_signals", "traffic_signals:direction", "railway", "barrier"}
src, dst = sys.argv[1:]
f = gzip.open(src) if src.endswith(".gz") else bz2.open(src) if src.endswith(".bz2") else open(src, "rb")
tags = lambda el, keep: {t.get("k"): t.get("v") for t in el.findall("tag") if keep is None or t.get("k") in keep}
nodes, ways, rels, bounds = {}, {}, {}, None
for _, el in ET.iterparse(f):
    if el.tag == "bounds" and bounds is None:
        bounds = {k: el.get(k) for k in ("minlat", "minlon", "maxlat", "maxlon") if el.get(k)}
    elif el.tag == "node":
        nodes[int(el.get("id"))] = (el.get("lat"), el.get("lon"), tags(el, NODE_TAGS)); el.clear()
    elif el.tag == "way":
        t = tags(el, None)
        if t.get("highway") in ROADS and t.get("area") != "yes":
            ways[int(el.get("id"))] = ([int(n.get("ref")) for n in el.findall("nd")], tags(el, WAY_TAGS))
        el.clear()
    elif el.tag == "relation":
        t = tags(el, None)
        if t.get("type") == "restriction":
            rels[int(el.get("id"))] = ([(m.get("type"), int(m.get("ref")), m.get("role")) for m in el.findall("member")], t)
        el.clear()
used = {n for nds, _ in ways.values() for n in nds if n in nodes}
esc = lambda s: s.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;").replace(">", "&gt;")
tag_lines = lambda t: ['    <tag k="%s" v="%s"/>' % (esc(k), esc(v)) for k, v in sorted(t.items())]
out = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6" generator="bevsim make-scenarios.sh osm-extract">',
       '  <note>Contains information from OpenStreetMap, (c) OpenStreetMap contributors, available under the '
       'Open Database License (ODbL 1.0): https://www.openstreetmap.org/copyright</note>']
if bounds:
    out.append("  <bounds " + " ".join('%s="%s"' % kv for kv in bounds.items()) + "/>")
for nid in sorted(used):
    lat, lon, t = nodes[nid]
    if t:
        out += ['  <node id="%d" lat="%s" lon="%s">' % (nid, lat, lon)] + tag_lines(t) + ["  </node>"]
    else:
        out.append('  <node id="%d" lat="%s" lon="%s"/>' % (nid, lat, lon))
for wid in sorted(ways):
    nds, t = ways[wid]
    nds = [n for n in nds if n in nodes]
    if len(nds) >= 2:
        out += ['  <way id="%d">' % wid] + ['    <nd ref="%d"/>' % n for n in nds] + tag_lines(t) + ["  </way>"]
for rid in sorted(rels):
    mem, t = rels[rid]
    if all((ty == "way" and ref in ways) or (ty == "node" and ref in used) for ty, ref, _ in mem):
        out += ['  <relation id="%d">' % rid]
        out += ['    <member type="%s" ref="%d" role="%s"/>' % (ty, ref, esc(ro or "")) for ty, ref, ro in mem]
        out += tag_lines(t) + ["  </relation>"]
out.append("</osm>")
open(dst, "w", encoding="utf-8").write("\n".join(out) + "\n")
PY
  xz -9e -c "$tmp" >"$2"
  rm -f "$tmp"
}

case "${1:-}" in
  library) library ;;
  family) [ $# -eq 4 ] || { echo "usage: $0 family DIR SEED N" >&2; exit 2; }; family "$2" "$3" "$4" ;;
  paper4) [ $# -eq 4 ] || { echo "usage: $0 paper4 DIR SEED N" >&2; exit 2; }; paper4 "$2" "$3" "$4" ;;
  osm) [ $# -eq 4 ] || [ $# -eq 5 ] || { echo "usage: $0 osm DIR SEED N [OSMDIR]" >&2; exit 2; }; osm "$2" "$3" "$4" "${5:-}" ;;
  osm-extract) [ $# -eq 3 ] || { echo "usage: $0 osm-extract IN.osm[.gz|.bz2] OUT.osm.xz" >&2; exit 2; }
    osm_extract "$2" "$3" ;;
  *) sed -n '2,18p' "$0" >&2; exit 2 ;;
esac
