#!/bin/bash
# spy-check.sh - check that lcm-spy decodes every imoabc message, under Xvfb.
#
# Starts Xvfb (display chosen by Xvfb itself), a tcpq hub on a free port of
# 127.0.0.1, lcm-spy (apps/lcm-spy.sh), then the planner daemon, the
# simulator and the goal sender on maps/map1.map, stops and resumes the goal
# (imoabc-goal --stop, --resume: robot_command_t on IMOABC_COMMAND), sets a
# deadline (imoabc-params: planner_params_t on IMOABC_PLANNER_PARAMS); after a
# few seconds takes a screenshot of the channel list, opens IMOABC_PARETO_SET
# (when xdotool is there) and takes a second one. Then a second simulator with
# --channel-prefix R2_ and a second lcm-spy with --channel-prefix R2_: the
# third screenshot, of that spy alone, must list only R2_IMOABC_MAP and
# R2_IMOABC_ROBOT_STATE. Every process it started is stopped by PID.
# Look at the screenshots: each channel should show its type and 0 in the
# "Undecodable" column.
#
# usage: tests/lcm/spy-check.sh [OUT_DIR]      [build/spy-check]
set -u
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=${IMOABC_BIN:-$ROOT/build/bin}
LCM_JAR=${LCM_JAR:-/usr/share/java/lcm.jar}
OUT=${1:-$ROOT/build/spy-check}
MAP=$ROOT/maps/map1.map
mkdir -p "$OUT"

PIDS=""
cleanup() {
    local p
    for p in $PIDS; do kill -TERM "$p" 2>/dev/null; done
    for p in $PIDS; do wait "$p" 2>/dev/null; done
    PIDS=""
}
trap cleanup EXIT
trap 'cleanup; exit 130' INT TERM

port_open() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
PORT=17800
while port_open $PORT; do PORT=$((PORT + 1)); done
URL=tcpq://127.0.0.1:$PORT

for tool in Xvfb import java; do
    command -v $tool >/dev/null || { echo "spy-check: $tool missing" >&2; exit 1; }
done

exec 4>"$OUT/display"
Xvfb -displayfd 4 -nolisten tcp -screen 0 1600x1000x24 >"$OUT/xvfb.log" 2>&1 &
PIDS="$! $PIDS"
n=0
while [ ! -s "$OUT/display" ] && [ $n -lt 50 ]; do sleep 0.1; n=$((n + 1)); done
export DISPLAY=:$(head -n 1 "$OUT/display")

java -cp "$LCM_JAR" lcm.lcm.TCPService $PORT >"$OUT/hub.log" 2>&1 &
PIDS="$! $PIDS"
n=0
while ! port_open $PORT; do
    n=$((n + 1)); [ $n -lt 100 ] || { echo "spy-check: no hub" >&2; exit 1; }
    sleep 0.1
done

"$ROOT/apps/lcm-spy.sh" --lcm-url "$URL" >"$OUT/spy.log" 2>&1 &
SPY_PID=$!
PIDS="$SPY_PID $PIDS"
sleep 4   # the spy subscribes before anything is published

"$BIN/imoabc-plannerd" --lcm-url "$URL" >"$OUT/plannerd.log" 2>&1 &
PIDS="$! $PIDS"
sleep 0.5
"$BIN/imoabc-sim" --map "$MAP" --lcm-url "$URL" --map-rate-hz 1 >"$OUT/sim.log" 2>&1 &
PIDS="$! $PIDS"
sleep 0.5
"$BIN/imoabc-goal" --lcm-url "$URL" --map "$MAP" --timeout 30 >"$OUT/goal.log" 2>&1 &
PIDS="$! $PIDS"
sleep 4
"$BIN/imoabc-goal" --lcm-url "$URL" --stop >"$OUT/stop.log" 2>&1
sleep 0.5
"$BIN/imoabc-goal" --lcm-url "$URL" --resume >"$OUT/resume.log" 2>&1
# planner_params_t on IMOABC_PLANNER_PARAMS: a deadline only (no replan).
"$BIN/imoabc-params" --lcm-url "$URL" --deadline-ms 500 >"$OUT/params.log" 2>&1
sleep 2

import -window root "$OUT/spy-channels.png"
if command -v xdotool >/dev/null; then
    # The channel list is sorted by name: IMOABC_PARETO_SET is the third row,
    # after IMOABC_COMMAND and IMOABC_MAP.
    xdotool mousemove 80 61 click --repeat 2 --delay 100 1
    sleep 2
    import -window root "$OUT/spy-pareto-set.png"
fi

# One robot of a fleet: the first spy goes, a filtered one comes.
kill -TERM "$SPY_PID" 2>/dev/null
wait "$SPY_PID" 2>/dev/null
rest=""; for p in $PIDS; do [ "$p" = "$SPY_PID" ] || rest="$rest $p"; done; PIDS=$rest
"$ROOT/apps/lcm-spy.sh" --lcm-url "$URL" --channel-prefix R2_ >"$OUT/spy-prefix.log" 2>&1 &
PIDS="$! $PIDS"
sleep 4
"$BIN/imoabc-sim" --map "$MAP" --lcm-url "$URL" --channel-prefix R2_ --start 40,20 \
    >"$OUT/sim-r2.log" 2>&1 &
PIDS="$! $PIDS"
sleep 4
import -window root "$OUT/spy-prefix-R2.png"
echo "spy-check: screenshots in $OUT"
