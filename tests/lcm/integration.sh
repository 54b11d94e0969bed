#!/bin/bash
# tests/lcm/integration.sh - multi-process integration test over tcpq on
# loopback: on every bundled map (maps/*.map) the whole system runs as in
# the demo (hub, logger, simulator, planner daemon, goal) and the simulated
# robot must reach the goal without a collision.
#
# The maps run two at a time, each on its own hub port, to stay well under
# two minutes on two cores. Each run is apps/lcm-demo.sh, which stops every
# process it started by PID. Asserts, per map:
#   - lcm-demo.sh exits 0 (goal reached, and the simulator saw no collision);
#   - the simulator's last line says "no collision";
#   - imoabc-goal printed REACHED;
#   - the log file exists and is not empty.
# And once, on the first map, a goal inside an obstacle: the daemon refuses
# it, and imoabc-goal must say why and exit 3 at once, not at its timeout.
# And a fleet on maps/map1.map (lcm-demo.sh --robots 2): two robots, each
# with its own prefix, daemon, simulator and goal on one hub, both reach
# their goals, and each simulator saw the other robot (so that "no
# collision" means something). Before all that, the scripts' own command
# lines: bad --robots, --route, --channel-prefix and --moving-obstacle values
# (and --compare, --dynamic where they cannot apply) are refused.
#
# usage: tests/lcm/integration.sh [MAP...]     (default: maps/*.map)
# Environment: IMOABC_BIN as for lcm-demo.sh; IMOABC_IT_OUT [build/integration].

set -u
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT=${IMOABC_IT_OUT:-$ROOT/build/integration}
TIMEOUT=${IMOABC_IT_TIMEOUT:-75}

if [ $# -gt 0 ]; then MAPS=("$@"); else MAPS=("$ROOT"/maps/*.map); fi
[ -f "${MAPS[0]}" ] || { echo "integration: no maps found"; exit 1; }
mkdir -p "$OUT"

port_open() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
# A free port for run i, from a range apart from the demo's default.
free_port() {
    local p=$((17900 + 10 * $1)) end=$((17900 + 10 * $1 + 10))
    while [ $p -lt $end ]; do
        if ! port_open $p; then echo $p; return 0; fi
        p=$((p + 1))
    done
    return 1
}

run_one() { # index map
    local i=$1 map=$2 name port dir
    name=$(basename "$map" .map)
    dir=$OUT/$name
    port=$(free_port "$i") || { echo "integration: $name: no free port" > "$dir.result"; return 1; }
    "$ROOT/apps/lcm-demo.sh" --map "$map" --out "$dir" --port "$port" --timeout "$TIMEOUT" \
        --quiet > "$dir.out" 2>&1
    echo $? > "$dir.rc"
}

fail=0
# The scripts' command lines: refused at once, with a reason, before any
# process starts. cli_case WANT_STATUS WANT_TEXT COMMAND...
cli_case() {
    local want=$1 text=$2 out rc
    shift 2
    out=$("$@" 2>&1); rc=$?
    if [ "$rc" -ne "$want" ] || ! printf '%s' "$out" | grep -qF -- "$text"; then
        echo "FAIL command line: $* -> status $rc (want $want), '$out' (want '$text')"
        fail=1
    fi
}
D=$ROOT/apps/lcm-demo.sh
cli_case 1 "want 1 to 4 robots" "$D" --robots 5
cli_case 1 "want a number of robots" "$D" --robots two
cli_case 1 "want SX,SY[,STH]:GX,GY" "$D" --robots 2 --route 1,2
cli_case 1 "numbers" "$D" --robots 2 --route 1,2:x,4
cli_case 1 "one route per robot at most" "$D" --robots 2 --route 1,2:3,4 --route 1,2:3,4 --route 1,2:3,4
cli_case 1 "with --robots give each robot a --route" "$D" --robots 2 --start 20,250
cli_case 1 "only maps/map1.map has default routes" "$D" --robots 2 --map "$ROOT/maps/map2.map"
cli_case 1 "--channel-prefix 'R1.': a prefix takes letters" "$D" --channel-prefix R1.
cli_case 1 "--moving-obstacle '1,2 3': want X0,Y0:X1,Y1:W,H:SPEED[:T0]" "$D" --moving-obstacle "1,2 3"
cli_case 1 "--moving-obstacle needs a value" "$D" --moving-obstacle
cli_case 1 "--compare compares a run with moving obstacles" "$D" --compare
cli_case 1 "--dynamic is a scenario on maps/map1.map" "$D" --dynamic --map "$ROOT/maps/map2.map"
cli_case 1 "are for one robot, not with --robots" "$D" --robots 2 --dynamic
cli_case 1 "30 characters, at most 29 with --robots" "$D" --robots 2 --channel-prefix ABCDEFGHIJKLMNOPQRSTUVWXYZ0123
cli_case 2 "--channel-prefix 'R1.': a prefix takes letters" "$ROOT/apps/lcm-spy.sh" --channel-prefix R1.
cli_case 2 "33 characters, at most 32" "$ROOT/apps/lcm-spy.sh" --channel-prefix ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456
[ "$fail" -eq 0 ] && echo "ok   command lines of lcm-demo.sh and lcm-spy.sh"

start=$(date +%s)
pids=()
i=0
for map in "${MAPS[@]}"; do
    mkdir -p "$OUT/$(basename "$map" .map)"
    run_one $i "$map" &
    pids+=($!)
    i=$((i + 1))
    # Two at a time: wait for the older one of each pair.
    if [ ${#pids[@]} -ge 2 ]; then wait "${pids[0]}"; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p"; done

# report NAME WHY OK-TEXT DIR: one line, ok or FAIL (with the run's output).
report() {
    if [ -z "$2" ]; then
        echo "ok   $1: $3"
    else
        echo "FAIL $1: $2 (see $4)"
        sed 's/^/     /' "$4.out"
        fail=1
    fi
}
for map in "${MAPS[@]}"; do
    name=$(basename "$map" .map)
    dir=$OUT/$name
    rc=$(cat "$dir.rc" 2>/dev/null || echo missing)
    why=""
    [ "$rc" = 0 ] || why="lcm-demo.sh exited with $rc"
    [ -z "$why" ] && ! tail -n 1 "$dir/sim.log" | grep -q 'no collision' && why="the simulator reports a collision"
    [ -z "$why" ] && ! grep -q 'REACHED' "$dir/goal.log" && why="imoabc-goal did not report REACHED"
    [ -z "$why" ] && [ ! -s "$dir/demo.lcmlog" ] && why="no LCM log written"
    report "$name" "$why" "$(grep -h 'REACHED' "$dir/goal.log" 2>/dev/null | sed 's/^imoabc-goal: //')" "$dir"
done

# The refusal: a goal inside Map1's right-hand block (360-390 x 230-270).
if [ "$(basename "${MAPS[0]}")" = map1.map ]; then
    dir=$OUT/refused
    mkdir -p "$dir"
    t0=$(date +%s)
    port=$(free_port 9)
    "$ROOT/apps/lcm-demo.sh" --map "${MAPS[0]}" --goal 380,250 --out "$dir" --port "$port" \
        --timeout "$TIMEOUT" --quiet > "$dir.out" 2>&1
    rc=$?
    took=$(( $(date +%s) - t0 ))
    why=""
    [ "$rc" = 3 ] || why="lcm-demo.sh exited with $rc, not 3"
    [ -z "$why" ] && ! grep -q 'refused request .*: goal (380, 250) is inside an obstacle (code 7)' \
        "$dir/goal.log" && why="imoabc-goal did not report the refusal and its reason"
    [ -z "$why" ] && [ "$took" -ge "$TIMEOUT" ] && why="it took the whole timeout"
    report refused "$why" "$(grep -h 'refused' "$dir/goal.log" 2>/dev/null | sed 's/^imoabc-goal: //') (${took} s)" "$dir"
fi
# The fleet: two robots on Map1, R1_ on the map's own route, R2_ along the
# bottom edge (lcm-demo.sh's default routes).
if [ "$(basename "${MAPS[0]}")" = map1.map ]; then
    dir=$OUT/fleet
    mkdir -p "$dir"
    port=$(free_port 8)
    "$ROOT/apps/lcm-demo.sh" --map "${MAPS[0]}" --robots 2 --out "$dir" --port "$port" \
        --timeout "$TIMEOUT" --quiet > "$dir.out" 2>&1
    rc=$?
    why=""
    [ "$rc" = 0 ] || why="lcm-demo.sh --robots 2 exited with $rc"
    for k in 1 2; do
        other=R$((3 - k))_
        [ -z "$why" ] && ! grep -q 'REACHED' "$dir/R$k/goal.log" && why="R${k}_ did not report REACHED"
        [ -z "$why" ] && ! tail -n 1 "$dir/R$k/sim.log" | grep -q 'no collision' && why="R${k}_'s simulator reports a collision"
        [ -z "$why" ] && ! grep -q "robot $other seen at" "$dir/R$k/sim.log" && why="R${k}_'s simulator never saw $other"
    done
    [ -z "$why" ] && ! grep -q 'all 2 robots reached their goals, no collision' "$dir.out" && why="no fleet summary"
    [ -z "$why" ] && [ ! -s "$dir/demo.lcmlog" ] && why="no LCM log written"
    report fleet "$why" "$(grep -h 'lcm-demo: map1 R' "$dir.out" | sed 's/^lcm-demo: map1 //; s/: REACHED the goal in/ in/; s/: robot at.*//' | tr '\n' ' ')" "$dir"
fi
echo "integration: ${#MAPS[@]} map(s) in $(( $(date +%s) - start )) s"
exit $fail
