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

fail=0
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
echo "integration: ${#MAPS[@]} map(s) in $(( $(date +%s) - start )) s"
exit $fail
