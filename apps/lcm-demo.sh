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
#   --robots N     a fleet: N robots, 1 to 4, on one map and one hub [1] (below)
#   --route SX,SY[,STH]:GX,GY  start pose and goal of robot k, the k-th --route
#                  (repeatable) [one robot: the map's; a fleet: below]
#   --channel-prefix P  put P before every channel name of the run: one robot's
#                  (R1_IMOABC_MAP ...), a fleet's (P + Rk_ for robot k, P +
#                  IMOABC_MAP for the map); the rule of the programs' option
#                  (letters, digits, _ - /), at most 32 characters, 29 in a fleet [none]
#   --out DIR      where the log and the process outputs go [build/demo/<map>]
#   --timeout S    give up after S seconds [90]
#   --port N       hub port [the first free one from 17700]
#   --spy          also start lcm-spy on the hub (needs a display)
#   --quiet        only the result line
#   --sim-arg A    pass A to imoabc-sim (repeatable)
#   --start X,Y[,TH]  start pose (for maps without one, e.g. ROS maps)
#   --goal X,Y     goal [the map's]
#   --moving-obstacle X0,Y0:X1,Y1:W,H:SPEED[:T0]  a box the simulator moves
#                  (imoabc-sim --moving-obstacle; repeatable, one robot only)
#   --compare      first run the same demo without the moving obstacles, then
#                  report the time lost to them (the two times to the goal)
#   --dynamic      the ready-made scenario on maps/map1.map: a 30 x 30 box moves
#                  from (250, 370) down into the gap above the middle block
#                  (250, 302) at 20 units/s, 4 s after the start, onto the
#                  first plan's path; implies --compare (make lcm-demo-dynamic)
#   A ROS map (.yaml) is in metres: the simulator says so in the map message,
#   and the daemon takes the unit from there.
#   The daemon drives the smoothed curve of its choice by default; -- --min-turn-radius 0
#   gives polylines, with a stop and a turn in place at every sharp corner.
#
# Fleet (--robots N, N >= 2): robot k runs its own simulator, daemon and goal
# client, all with --channel-prefix Rk_ (R1_IMOABC_ROBOT_STATE ...) except the
# map: every simulator publishes the one map on IMOABC_MAP and every daemon
# reads it there (with --channel-prefix P: P + Rk_, and P + IMOABC_MAP). Each simulator watches the other robots' states
# (--other-robots) and treats their bodies as obstacles: touching one is a
# collision, the demo's failure. The daemons do not plan around each other,
# so the routes must keep the robots apart. On maps/map1.map, without --route:
#   R1_  20,250 -> 480,250     the map's own start and goal, through the middle
#   R2_  40,20 -> 460,20       along the bottom edge, left to right
#   R3_  460,480 -> 40,480     along the top edge, right to left
#   R4_  480,60 -> 480,170     up the right edge, below R1_'s goal
# --sim-arg and the options after -- go to every robot's simulator and daemon.
# Each robot's outputs go to OUT/Rk/ (plannerd.log, sim.log, goal.log); the
# summary has one line per robot. Exit status: 0 when every robot reached its
# goal with no collision, 2 when a simulator saw a collision, else the status
# of the first robot that failed. Watch one robot:
#   apps/lcm-spy.sh --lcm-url tcpq://127.0.0.1:PORT --channel-prefix R2_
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
ROBOTS=1
MAX_ROBOTS=4
ROUTES=()
ONE_ROBOT_ARGS=0  # --start or --goal given
PREFIX=""
MOVING=()
COMPARE=0
DYNAMIC=0
ORIG_ARGS=("$@")
DYNAMIC_BOX="250,370:250,302:30,30:20:4"

say() { [ "$QUIET" -eq 1 ] || echo "lcm-demo: $*"; }
die() { echo "lcm-demo: $*" >&2; exit 1; }

# Options that take a value must have one.
need() { [ $# -ge 2 ] || die "$1 needs a value (see --help)"; }
while [ $# -gt 0 ]; do
    case "$1" in
        --map|--out|--timeout|--port|--sim-arg|--start|--goal|--robots|--route|--channel-prefix|--moving-obstacle)
            need "$@" ;;
    esac
    case "$1" in
        --map) MAP=$2; shift 2 ;;
        --out) OUT=$2; shift 2 ;;
        --timeout) TIMEOUT=$2; shift 2 ;;
        --port) PORT=$2; shift 2 ;;
        --spy) SPY=1; shift ;;
        --quiet) QUIET=1; shift ;;
        --sim-arg) SIM_ARGS="$SIM_ARGS $2"; shift 2 ;;
        --start) SIM_ARGS="$SIM_ARGS --start $2"; ONE_ROBOT_ARGS=1; shift 2 ;;
        --goal) GOAL_ARGS="--goal $2"; ONE_ROBOT_ARGS=1; shift 2 ;;
        --robots) ROBOTS=$2; shift 2 ;;
        --route) ROUTES+=("$2"); shift 2 ;;
        --channel-prefix) PREFIX=$2; shift 2 ;;
        --moving-obstacle) MOVING+=("$2"); shift 2 ;;
        --compare) COMPARE=1; shift ;;
        --dynamic) MOVING+=("$DYNAMIC_BOX"); COMPARE=1; DYNAMIC=1; shift ;;
        --) shift; break ;;
        -h|--help) sed -n '2,/^[^#]/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) die "unknown option $1 (see --help)" ;;
    esac
done

case "$TIMEOUT" in ''|*[!0-9.]*|*.*.*) die "--timeout '$TIMEOUT': want seconds, a number > 0" ;; esac
[ -z "$PORT" ] || case "$PORT" in *[!0-9]*) die "--port '$PORT': want a port number" ;; esac
case "$ROBOTS" in
    ''|*[!0-9]*) die "--robots '$ROBOTS': want a number of robots, 1 to $MAX_ROBOTS" ;;
esac
[ "$ROBOTS" -ge 1 ] && [ "$ROBOTS" -le "$MAX_ROBOTS" ] ||
    die "--robots $ROBOTS: want 1 to $MAX_ROBOTS robots"
[ ${#ROUTES[@]} -le "$ROBOTS" ] ||
    die "${#ROUTES[@]} --route for $ROBOTS robot(s): one route per robot at most"
# A route is SX,SY[,STH]:GX,GY: two or three numbers, a colon, two numbers
# (the programs check the numbers themselves).
for r in "${ROUTES[@]}"; do
    bad="--route '$r': want SX,SY[,STH]:GX,GY, decimal numbers"
    case "$r" in *:*:*|:*|*:|*[!0-9.,:+-]*|*,|,*|*,:*|*:,*|*,,*) die "$bad" ;; *:*) ;; *) die "$bad" ;; esac
    case "${r%%:*}" in *,*,*,*) die "$bad" ;; *,*) ;; *) die "$bad" ;; esac
    case "${r#*:}" in *,*,*) die "$bad" ;; *,*) ;; *) die "$bad" ;; esac
done
# The programs' rule (apps/cli.c), checked before anything starts; a fleet
# adds Rk_ to it, and the programs' limit is 32.
case "$PREFIX" in
    *[!A-Za-z0-9_/-]*)
        die "--channel-prefix '$PREFIX': a prefix takes letters, digits, _, - and / (LCM reads channel names as regular expressions)" ;;
esac
if [ "$ROBOTS" -gt 1 ]; then MAX_PREFIX=29; else MAX_PREFIX=32; fi
[ ${#PREFIX} -le $MAX_PREFIX ] ||
    die "--channel-prefix '$PREFIX': ${#PREFIX} characters, at most $MAX_PREFIX$([ "$ROBOTS" -gt 1 ] && echo " with --robots (Rk_ follows it)")"
PFX_ARGS=""
[ -z "$PREFIX" ] || PFX_ARGS="--channel-prefix $PREFIX"
# Each simulator of a fleet would publish the shared map with its own boxes,
# at its own times: the daemons would see it flap.
if [ "$ROBOTS" -gt 1 ] && [ ${#MOVING[@]} -gt 0 ]; then
    die "--moving-obstacle and --dynamic are for one robot, not with --robots"
fi
[ "$COMPARE" -eq 0 ] || [ ${#MOVING[@]} -gt 0 ] ||
    die "--compare compares a run with moving obstacles against one without: give --moving-obstacle"
for m in "${MOVING[@]}"; do
    # The simulator checks the numbers; no space, so it stays one word.
    case "$m" in *[!0-9.,:eE+-]*|'') die "--moving-obstacle '$m': want X0,Y0:X1,Y1:W,H:SPEED[:T0], decimal numbers" ;; esac
    SIM_ARGS="$SIM_ARGS --moving-obstacle $m"
done
if [ "$ROBOTS" -gt 1 ] && [ "$ONE_ROBOT_ARGS" -eq 1 ]; then
    die "--start and --goal are for one robot; with --robots give each robot a --route SX,SY[,STH]:GX,GY"
fi
if [ "$ROBOTS" -eq 1 ] && [ ${#ROUTES[@]} -eq 1 ]; then
    [ "$ONE_ROBOT_ARGS" -eq 0 ] || die "--route and --start/--goal: give one or the other"
    SIM_ARGS="$SIM_ARGS --start ${ROUTES[0]%%:*}"
    GOAL_ARGS="--goal ${ROUTES[0]#*:}"
fi

if [ -z "$MAP" ]; then
    if [ -f "$ROOT/maps/map1.map" ]; then
        MAP=$ROOT/maps/map1.map
    else
        MAP=$(ls "$ROOT"/maps/*.map 2>/dev/null | head -n 1)
    fi
fi
[ -n "$MAP" ] && [ -f "$MAP" ] || die "no map: give --map FILE"
# The fleet's routes: --route, else map1's table (the head comment).
if [ "$ROBOTS" -gt 1 ]; then
    MAP1_ROUTES=("20,250,0:480,250" "40,20,0:460,20" "460,480,3.14159265:40,480"
                 "480,60,1.57079633:480,170")
    for ((k = ${#ROUTES[@]}; k < ROBOTS; k++)); do
        [ "$(basename "$MAP")" = map1.map ] ||
            die "no route for robot $((k + 1)) on $MAP (only maps/map1.map has default routes): give --route SX,SY[,STH]:GX,GY for each robot"
        ROUTES+=("${MAP1_ROUTES[$k]}")
    done
fi

[ "$DYNAMIC" -eq 0 ] || [ "$(basename "$MAP")" = map1.map ] ||
    die "--dynamic is a scenario on maps/map1.map; on $MAP give --moving-obstacle (and --compare)"
NAME=$(basename "$MAP" | sed 's/\.[^.]*$//')
[ -n "$OUT" ] || OUT=$ROOT/build/demo/$NAME
mkdir -p "$OUT" || die "cannot create $OUT"
OUT=$(cd "$OUT" && pwd)

# --compare: the same demo without the moving obstacles first, in OUT/baseline,
# so that the time lost is measured against a run of this machine, now.
BASE_TIME=""
if [ "$COMPARE" -eq 1 ]; then
    base_args=()
    skip=0
    for a in "${ORIG_ARGS[@]}"; do
        if [ $skip -eq 1 ]; then skip=0; continue; fi
        case "$a" in
            --moving-obstacle|--out) skip=1 ;;
            --compare|--dynamic|--quiet|--spy) ;;
            *) base_args+=("$a") ;;
        esac
    done
    say "the same demo without the moving obstacles first (for the time lost), in $OUT/baseline"
    BASE_LINE=$("$0" --quiet --out "$OUT/baseline" "${base_args[@]}" 2>&1 | grep 'REACHED' | head -n 1)
    BASE_TIME=$(echo "$BASE_LINE" | sed -n 's/.*REACHED the goal in \([0-9.]*\) s.*/\1/p')
    [ -n "$BASE_TIME" ] || die "the run without the moving obstacles did not reach its goal (see $OUT/baseline)"
    say "without the moving obstacles: ${BASE_LINE#*: }"
fi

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

# A fleet: robot k's daemon, simulator and goal client with prefix Rk_, the
# map shared on IMOABC_MAP (the head comment). Returns the demo's status.
run_fleet() {
    local k j pfx others dir start goal sx sy gx gy th n rc sim_rc
    local -a dpid spid gpid grc src
    local map_ch=${PREFIX}IMOABC_MAP
    for ((k = 1; k <= ROBOTS; k++)); do
        pfx=${PREFIX}R${k}_; dir=$OUT/R$k
        mkdir -p "$dir" || die "cannot create $dir"
        rm -f "$dir/plannerd.log"
        # shellcheck disable=SC2086
        "$BIN/imoabc-plannerd" --lcm-url "$URL" --channel-prefix "$pfx" --map-channel "$map_ch" \
            "$@" >"$dir/plannerd.log" 2>&1 &
        dpid[k]=$!
        started "${dpid[k]}" TERM
    done
    for ((k = 1; k <= ROBOTS; k++)); do
        n=0
        while ! grep -q 'started' "$OUT/R$k/plannerd.log" 2>/dev/null; do
            n=$((n + 1))
            [ $n -lt 50 ] || die "robot ${PREFIX}R${k}_'s planner daemon did not start (see $OUT/R$k/plannerd.log)"
            sleep 0.1
        done
    done
    sleep 0.3
    for ((k = 1; k <= ROBOTS; k++)); do
        pfx=${PREFIX}R${k}_; dir=$OUT/R$k
        others=""
        for ((j = 1; j <= ROBOTS; j++)); do
            [ $j -eq $k ] || others="$others${others:+,}${PREFIX}R${j}_"
        done
        start=${ROUTES[k - 1]%%:*}
        # No heading given: face the goal.
        case "$start" in
            *,*,*) ;;
            *) sx=${start%%,*}; sy=${start#*,}; goal=${ROUTES[k - 1]#*:}
               gx=${goal%%,*}; gy=${goal#*,}
               th=$(awk -v a="$sx" -v b="$sy" -v c="$gx" -v d="$gy" 'BEGIN { printf "%.6f", atan2(d - b, c - a) }')
               start="$start,$th" ;;
        esac
        # shellcheck disable=SC2086
        "$BIN/imoabc-sim" --map "$MAP" --lcm-url "$URL" --channel-prefix "$pfx" \
            --map-channel "$map_ch" --other-robots "$others" --start "$start" $SIM_ARGS \
            >"$dir/sim.log" 2>&1 &
        spid[k]=$!
        started "${spid[k]}" TERM
    done
    if [ "$SPY" -eq 1 ]; then
        [ -n "${DISPLAY:-}" ] || say "no DISPLAY: lcm-spy will not open (try Xvfb, see docs/lcm.md)"
        IMOABC_TYPES_JAR=$TYPES_JAR LCM_JAR=$LCM_JAR "$ROOT/apps/lcm-spy.sh" --lcm-url "$URL" \
            >"$OUT/spy.log" 2>&1 &
        started $! TERM
    fi
    sleep 0.5
    for ((k = 1; k <= ROBOTS; k++)); do
        if ! kill -0 "${spid[k]}" 2>/dev/null; then
            cat "$OUT/R$k/sim.log" >&2
            die "robot ${PREFIX}R${k}_'s simulator did not start"
        fi
    done
    if [ "$QUIET" -eq 1 ]; then GQ=--quiet; else GQ=""; fi
    for ((k = 1; k <= ROBOTS; k++)); do
        pfx=${PREFIX}R${k}_; dir=$OUT/R$k
        say "$pfx: ${ROUTES[k - 1]%%:*} -> ${ROUTES[k - 1]#*:}"
        # shellcheck disable=SC2086
        "$BIN/imoabc-goal" --lcm-url "$URL" --channel-prefix "$pfx" --map "$MAP" \
            --goal "${ROUTES[k - 1]#*:}" --timeout "$TIMEOUT" $GQ >"$dir/goal.log" 2>&1 &
        gpid[k]=$!
        started "${gpid[k]}" TERM
        if [ "$QUIET" -eq 0 ]; then
            (tail -f "$dir/goal.log" --pid="${gpid[k]}" 2>/dev/null | sed -u "s/^imoabc-goal: /$pfx /") &
        fi
    done
    for ((k = 1; k <= ROBOTS; k++)); do
        wait "${gpid[k]}"
        grc[k]=$?
        reaped "${gpid[k]}"
    done
    sleep 0.2
    # The simulators' verdicts: 2 is a collision.
    for ((k = 1; k <= ROBOTS; k++)); do
        kill -TERM "${spid[k]}" 2>/dev/null
        wait "${spid[k]}" 2>/dev/null
        src[k]=$?
        reaped "${spid[k]}"
    done
    cleanup
    trap - EXIT INT TERM

    rc=0; sim_rc=0
    for ((k = 1; k <= ROBOTS; k++)); do
        pfx=${PREFIX}R${k}_; dir=$OUT/R$k
        [ "${grc[k]}" -ne 0 ] || [ "${src[k]}" -ne 2 ] || grc[k]=2
        [ "${src[k]}" -ne 2 ] || sim_rc=2
        RESULT=$(grep -E 'REACHED|FAILED' "$dir/goal.log" | tail -n 1)
        [ -n "$RESULT" ] || RESULT="imoabc-goal exited with status ${grc[k]}"
        if [ "${grc[k]}" -eq 0 ]; then
            echo "lcm-demo: $NAME $pfx: ${RESULT#imoabc-goal: }"
        else
            echo "lcm-demo: $NAME $pfx: FAILED (status ${grc[k]}): ${RESULT#imoabc-goal: }" >&2
            grep -h 'COLLISION' "$dir/sim.log" | sed "s/^/lcm-demo: $NAME $pfx: /" >&2
            [ "$rc" -ne 0 ] || rc=${grc[k]}
        fi
    done
    [ "$sim_rc" -ne 2 ] || rc=2
    if [ "$rc" -eq 0 ]; then
        echo "lcm-demo: $NAME: all $ROBOTS robots reached their goals, no collision"
    else
        echo "lcm-demo: $NAME: FAILED (status $rc): not every robot reached its goal without a collision" >&2
    fi
    echo "lcm-demo: log $LOG (replay: lcm-logplayer -l tcpq://127.0.0.1:PORT $LOG with a hub on PORT)"
    return $rc
}
if [ "$ROBOTS" -gt 1 ]; then
    run_fleet "$@"
    exit $?
fi
# shellcheck disable=SC2086
"$BIN/imoabc-plannerd" --lcm-url "$URL" $PFX_ARGS "$@" >"$OUT/plannerd.log" 2>&1 &
started $! TERM
n=0
while ! grep -q 'started' "$OUT/plannerd.log" 2>/dev/null; do
    n=$((n + 1)); [ $n -lt 50 ] || die "the planner daemon did not start (see $OUT/plannerd.log)"
    sleep 0.1
done
sleep 0.3

# shellcheck disable=SC2086
"$BIN/imoabc-sim" --map "$MAP" --lcm-url "$URL" $PFX_ARGS $SIM_ARGS >"$OUT/sim.log" 2>&1 &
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
"$BIN/imoabc-goal" --lcm-url "$URL" --map "$MAP" $PFX_ARGS $GOAL_ARGS --timeout "$TIMEOUT" $GQ \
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
    if [ ${#MOVING[@]} -gt 0 ]; then
        # Replans are the daemon's sets planned again for this goal; the
        # time lost is this run's time to the goal less the run's without
        # the obstacles (--compare), both as imoabc-goal measured them.
        REPLANS=$(grep -c '(replan)' "$OUT/plannerd.log")
        UPDATES=$(grep -c 'map update' "$OUT/sim.log")
        T_OBS=$(echo "$RESULT" | sed -n 's/.*REACHED the goal in \([0-9.]*\) s.*/\1/p')
        if [ -n "$BASE_TIME" ] && [ -n "$T_OBS" ]; then
            LOST=$(awk -v a="$T_OBS" -v b="$BASE_TIME" 'BEGIN { printf "%.1f", a - b }')
            echo "lcm-demo: $NAME: moving obstacles: $UPDATES map updates, $REPLANS replans, time lost $LOST s ($T_OBS s against $BASE_TIME s without them)"
        else
            echo "lcm-demo: $NAME: moving obstacles: $UPDATES map updates, $REPLANS replans (time lost: run with --compare)"
        fi
    fi
else
    echo "lcm-demo: $NAME: FAILED (status $RC): ${RESULT#imoabc-goal: }" >&2
    grep -h 'COLLISION' "$OUT/sim.log" >&2
fi
# The tracking plot of the run: measured wheel speeds and the distance from
# the path followed, against time (docs/rendering.md).
if [ -x "$BIN/imoabc-render" ]; then
    # shellcheck disable=SC2086
    if "$BIN/imoabc-render" --lcm-log "$LOG" $PFX_ARGS --tracking-png "$OUT/tracking.png" \
        >"$OUT/tracking.log" 2>&1; then
        say "tracking plot $OUT/tracking.png"
    else
        say "no tracking plot (see $OUT/tracking.log)"
    fi
fi
echo "lcm-demo: log $LOG (replay: lcm-logplayer -l tcpq://127.0.0.1:PORT $LOG with a hub on PORT)"
exit $RC
