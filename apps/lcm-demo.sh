#!/bin/bash
# lcm-demo.sh - the whole system in one command; every client talks to the
# hub over loopback.
#
# Starts an LCM tcpq hub on a free port (LCM's hub has no bind address: it
# listens on every interface; see docs/lcm.md), lcm-logger, the robot
# simulator on a map, the planner daemon, then sends the map's goal with
# imoabc-goal and waits until the robot reaches it (or collides, or the
# planner fails, or the timeout passes). Every process it started is stopped
# by its PID on the way out, whatever happens. Prints the result and where
# the log is. Exit status: that of imoabc-goal (0 reached, 2 collision,
# 3 planner failure, 4 timeout, 1 error), or 2 when the simulator reports a
# collision, or 1 when something could not start.
#
# usage: apps/lcm-demo.sh [options] [-- extra imoabc-plannerd options]
#   --map FILE     map to run on [maps/map1.map, else the first maps/*.map]
#   --out DIR      where the log and the process outputs go [build/demo/<map>]
#   --timeout S    give up after S seconds [90]
#   --port N       hub port [the first free one from 17700]
#   --spy          also start lcm-spy on the hub (needs a display)
#   --quiet        only the result line
#   --sim-arg A    pass A to imoabc-sim (repeatable)
#   --start X,Y[,TH]  start pose (for maps without one, e.g. ROS maps)
#   --goal X,Y     goal [the map's]
#   A ROS map (.yaml) is in metres: the simulator says so in the map message,
#   and the daemon takes the unit from there.
#   The daemon drives the smoothed curve of its choice by default; -- --min-turn-radius 0
#   gives polylines, with a stop and a turn in place at every sharp corner.
#
# Environment: IMOABC_BIN (programs) [build/bin], LCM_JAR [/usr/share/java/lcm.jar],
# IMOABC_TYPES_JAR (lcm-spy types) [build/imoabc-types.jar].

set -u

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${IMOABC_BIN:-$ROOT/build/bin}
LCM_JAR=${LCM_JAR:-/usr/share/java/lcm.jar}
TYPES_JAR=${IMOABC_TYPES_JAR:-$ROOT/build/imoabc-types.jar}

MAP=""
OUT=""
TIMEOUT=90
PORT=""
SPY=0
QUIET=0
SIM_ARGS=""
GOAL_ARGS=""

say() { [ "$QUIET" -eq 1 ] || echo "lcm-demo: $*"; }
die() { echo "lcm-demo: $*" >&2; exit 1; }

# Options that take a value must have one.
need() { [ $# -ge 2 ] || die "$1 needs a value (see --help)"; }
while [ $# -gt 0 ]; do
    case "$1" in
        --map|--out|--timeout|--port|--sim-arg|--start|--goal) need "$@" ;;
    esac
    case "$1" in
        --map) MAP=$2; shift 2 ;;
        --out) OUT=$2; shift 2 ;;
        --timeout) TIMEOUT=$2; shift 2 ;;
        --port) PORT=$2; shift 2 ;;
        --spy) SPY=1; shift ;;
        --quiet) QUIET=1; shift ;;
        --sim-arg) SIM_ARGS="$SIM_ARGS $2"; shift 2 ;;
        --start) SIM_ARGS="$SIM_ARGS --start $2"; shift 2 ;;
        --goal) GOAL_ARGS="--goal $2"; shift 2 ;;
        --) shift; break ;;
        -h|--help) sed -n '2,28p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) die "unknown option $1 (see --help)" ;;
    esac
done

case "$TIMEOUT" in ''|*[!0-9.]*|*.*.*) die "--timeout '$TIMEOUT': want seconds, a number > 0" ;; esac
[ -z "$PORT" ] || case "$PORT" in *[!0-9]*) die "--port '$PORT': want a port number" ;; esac

if [ -z "$MAP" ]; then
    if [ -f "$ROOT/maps/map1.map" ]; then
        MAP=$ROOT/maps/map1.map
    else
        MAP=$(ls "$ROOT"/maps/*.map 2>/dev/null | head -n 1)
    fi
fi
[ -n "$MAP" ] && [ -f "$MAP" ] || die "no map: give --map FILE"
NAME=$(basename "$MAP" | sed 's/\.[^.]*$//')
[ -n "$OUT" ] || OUT=$ROOT/build/demo/$NAME
mkdir -p "$OUT" || die "cannot create $OUT"
OUT=$(cd "$OUT" && pwd)

for p in imoabc-sim imoabc-plannerd imoabc-goal; do
    [ -x "$BIN/$p" ] || die "$BIN/$p is missing: run make first"
done
[ -f "$LCM_JAR" ] || die "$LCM_JAR is missing (Debian package liblcm-java)"
command -v java >/dev/null 2>&1 || die "java is missing (openjdk-17-jre-headless)"
command -v lcm-logger >/dev/null 2>&1 || die "lcm-logger is missing (liblcm-bin)"

# A port is taken when something accepts a connection on it.
port_open() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
PIDS=""
GOAL_PID=""
cleanup() {
    # Stop in reverse order of start, each by its own PID: SIGTERM (SIGINT
    # for lcm-logger, which flushes on it), then SIGKILL after 3 s.
    for entry in $PIDS; do
        pid=${entry%%:*}; sig=${entry#*:}
        kill -"$sig" "$pid" 2>/dev/null
    done
    for entry in $PIDS; do
        pid=${entry%%:*}; n=0
        while kill -0 "$pid" 2>/dev/null && [ $n -lt 30 ]; do sleep 0.1; n=$((n + 1)); done
        kill -9 "$pid" 2>/dev/null
    done
    PIDS=""
}
trap 'cleanup' EXIT
trap 'cleanup; exit 130' INT TERM
# Prepend, so that cleanup stops the last started first.
started() { PIDS="$1:$2 $PIDS"; }
# Forget a process that has been waited for, so its PID is never signalled
# again (it may belong to someone else by then).
reaped() {
    local e rest=""
    for e in $PIDS; do [ "${e%%:*}" = "$1" ] || rest="$rest $e"; done
    PIDS=$rest
}


# Start the hub on a free port. Other programs may take a port between our
# check and the hub's bind: the hub then logs a BindException (and keeps
# running), while a hub that listens logs a "clients" line each second. So
# wait for one or the other, and move on to the next port when we lost.
start_hub() { # port -> 0 when our hub listens on it
    local n=0
    java -cp "$LCM_JAR" lcm.lcm.TCPService "$1" >"$OUT/hub.log" 2>&1 &
    HUB_PID=$!
    started $HUB_PID TERM
    while [ $n -lt 100 ]; do
        if grep -q 'Exception' "$OUT/hub.log" 2>/dev/null; then break; fi
        if grep -q 'clients' "$OUT/hub.log" 2>/dev/null && port_open "$1"; then return 0; fi
        kill -0 $HUB_PID 2>/dev/null || break
        sleep 0.1; n=$((n + 1))
    done
    kill -TERM $HUB_PID 2>/dev/null
    wait $HUB_PID 2>/dev/null
    reaped $HUB_PID
    return 1
}
if [ -n "$PORT" ]; then
    port_open "$PORT" && die "port $PORT is in use"
    start_hub "$PORT" || die "the tcpq hub did not come up on $PORT (see $OUT/hub.log)"
else
    p=17700
    while [ $p -lt 17800 ]; do
        if ! port_open $p && start_hub $p; then PORT=$p; break; fi
        p=$((p + 1))
    done
    [ -n "$PORT" ] || die "no tcpq hub could start on a free port in 17700-17799"
fi
URL="tcpq://127.0.0.1:$PORT"
say "map $MAP, hub $URL, output in $OUT"

LOG=$OUT/demo.lcmlog
rm -f "$LOG"
lcm-logger --lcm-url="$URL" -f "$LOG" >"$OUT/logger.log" 2>&1 &
started $! INT

# The daemon starts first. The simulator republishes the map every second
# (its default), so a daemon restarted mid-run still gets it; the daemon
# ignores a repeat of the map in force (same map_id), so this never
# restarts a run.
# The map message says its unit (metres for a ROS map, from the file), so
# the daemon sizes the robot in the map's units without being told.
"$BIN/imoabc-plannerd" --lcm-url "$URL" "$@" >"$OUT/plannerd.log" 2>&1 &
started $! TERM
n=0
while ! grep -q 'started' "$OUT/plannerd.log" 2>/dev/null; do
    n=$((n + 1)); [ $n -lt 50 ] || die "the planner daemon did not start (see $OUT/plannerd.log)"
    sleep 0.1
done
sleep 0.3

# shellcheck disable=SC2086
"$BIN/imoabc-sim" --map "$MAP" --lcm-url "$URL" $SIM_ARGS >"$OUT/sim.log" 2>&1 &
SIM_PID=$!
started $SIM_PID TERM

if [ "$SPY" -eq 1 ]; then
    # apps/lcm-spy.sh runs lcm.spy.Spy with our types on Java 17 (the Debian
    # wrapper does not start there); it needs a display (Xvfb will do).
    [ -n "${DISPLAY:-}" ] || say "no DISPLAY: lcm-spy will not open (try Xvfb, see docs/lcm.md)"
    IMOABC_TYPES_JAR=$TYPES_JAR LCM_JAR=$LCM_JAR "$ROOT/apps/lcm-spy.sh" --lcm-url "$URL" \
        >"$OUT/spy.log" 2>&1 &
    started $! TERM
fi

sleep 0.5
if ! kill -0 "$SIM_PID" 2>/dev/null; then
    cat "$OUT/sim.log" >&2
    die "the simulator did not start"
fi

if [ "$QUIET" -eq 1 ]; then GQ=--quiet; else GQ=""; fi
# shellcheck disable=SC2086
"$BIN/imoabc-goal" --lcm-url "$URL" --map "$MAP" $GOAL_ARGS --timeout "$TIMEOUT" $GQ \
    >"$OUT/goal.log" 2>&1 &
GOAL_PID=$!
started $GOAL_PID TERM
[ "$QUIET" -eq 1 ] || tail -f "$OUT/goal.log" --pid=$GOAL_PID 2>/dev/null &
wait $GOAL_PID
RC=$?
reaped $GOAL_PID
sleep 0.2

# Stop the simulator first and read its verdict: 2 means it saw a collision.
kill -TERM "$SIM_PID" 2>/dev/null
wait "$SIM_PID" 2>/dev/null
SIM_RC=$?
reaped "$SIM_PID"
cleanup
trap - EXIT INT TERM

if [ $RC -eq 0 ] && [ $SIM_RC -eq 2 ]; then RC=2; fi
RESULT=$(grep -E 'REACHED|FAILED' "$OUT/goal.log" | tail -n 1)
[ -n "$RESULT" ] || RESULT="imoabc-goal exited with status $RC"
if [ $RC -eq 0 ]; then
    echo "lcm-demo: $NAME: ${RESULT#imoabc-goal: }"
else
    echo "lcm-demo: $NAME: FAILED (status $RC): ${RESULT#imoabc-goal: }" >&2
    grep -h 'COLLISION' "$OUT/sim.log" >&2
fi
echo "lcm-demo: log $LOG (replay: lcm-logplayer -l tcpq://127.0.0.1:PORT $LOG with a hub on PORT)"
exit $RC
