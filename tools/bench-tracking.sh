#!/bin/sh
# tools/bench-tracking.sh - polylines against smoothed curves in the LCM demo
# (make bench-track; docs/bench/tracking.md, docs/smoothing.md).
#
# Runs apps/lcm-demo.sh TRACK_RUNS times (default 3) on every maps/*.map and,
# when ../shared/maps holds it, on the ROS map smoothers_world (start 2.5,1.5,
# goal 14,12, metres), once with the daemon's polylines (--min-turn-radius 0:
# stop and turn at every sharp corner) and once with its default curves (R from
# the robot). track-report measures each run from the demo's log; the table
# gives the median of the runs per map and mode. The first run of each pair
# also gives a plot of w1, w2 and the cross-track error against time.
#
# usage: tools/bench-tracking.sh [--out FILE] [--work DIR] [--plots DIR] [--measure-only]
#   --measure-only  measure the logs a previous run left in --work again, without
#                   running the demo (after a change of track-report)
# Environment: IMOABC_BIN (programs) [build/bin], TRACK_RUNS [3].
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${IMOABC_BIN:-$ROOT/build/bin}
RUNS=${TRACK_RUNS:-3}
OUT=""
WORK=$ROOT/build/bench-track
PLOTS=$ROOT/docs/bench
MEASURE_ONLY=0
while [ $# -gt 0 ]; do
    case "$1" in
        --out) OUT=$2; shift 2 ;;
        --work) WORK=$2; shift 2 ;;
        --plots) PLOTS=$2; shift 2 ;;
        --measure-only) MEASURE_ONLY=1; shift ;;
        *) echo "usage: $0 [--out FILE] [--work DIR] [--plots DIR] [--measure-only]" >&2; exit 2 ;;
    esac
done
mkdir -p "$WORK" "$PLOTS" || exit 1
RESULTS=$WORK/results.txt
: > "$RESULTS"

# One run: name mode k map unit demo-args... -- daemon-args...
run_one() {
    name=$1; mode=$2; k=$3; map=$4; unit=$5; shift 5
    dir=$WORK/$name-$mode-$k
    if [ "$MEASURE_ONLY" -eq 1 ]; then
        rc=$(sed -n 's/^rc=//p' "$dir.rc" 2>/dev/null)
        if [ -z "$rc" ]; then
            if grep -q 'REACHED' "$dir.out" 2>/dev/null; then rc=0; else rc=1; fi
        fi
    else
        rm -rf "$dir"
        "$ROOT/apps/lcm-demo.sh" --map "$map" --out "$dir" --quiet "$@" >"$dir.out" 2>&1
        rc=$?
        echo "rc=$rc" > "$dir.rc"
    fi
    png=""
    if [ "$k" -eq 1 ]; then png="--png $PLOTS/tracking-$name-$mode.png"; fi
    title="$name, $mode"
    # shellcheck disable=SC2086
    line=$("$BIN/track-report" --lcm-log "$dir/demo.lcmlog" --map-unit-m "$unit" \
        --csv "$dir/track.csv" --title "$title" $png 2>>"$dir.report")
    [ -n "$line" ] || line="reached=0"
    echo "$name $mode $k rc=$rc $line" >> "$RESULTS"
    echo "bench-tracking: $name $mode run $k: rc=$rc $line"
}

MAPS=$(ls "$ROOT"/maps/*.map | sort)
ROS=$ROOT/../shared/maps/ros/smoothers_world.yaml
k=1
while [ $k -le "$RUNS" ]; do
    for m in $MAPS; do
        name=$(basename "$m" .map)
        run_one "$name" polylines $k "$m" 0.01 -- --min-turn-radius 0
        run_one "$name" curves $k "$m" 0.01
    done
    if [ -f "$ROS" ]; then
        run_one smoothers_world polylines $k "$ROS" 1 --start 2.5,1.5 --goal 14,12 --timeout 150 \
            -- --map-unit-m 1 --min-turn-radius 0
        run_one smoothers_world curves $k "$ROS" 1 --start 2.5,1.5 --goal 14,12 --timeout 150 \
            -- --map-unit-m 1
    fi
    k=$((k + 1))
done

# Medians per map and mode (awk: sort each column's values).
table=$(awk '
function val(s, key,   i, n, kv) {
    n = split(s, kv, " ")
    for (i = 1; i <= n; i++) if (index(kv[i], key "=") == 1) return substr(kv[i], length(key) + 2)
    return ""
}
function median(list,   a, n, i, j, t) {
    n = split(list, a, " ")
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] + 0 < a[i] + 0) { t = a[i]; a[i] = a[j]; a[j] = t }
    if (n == 0) return "-"
    return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
}
{
    key = $1 " " $2
    if (!(key in seen)) { seen[key] = 1; order[++nk] = key }
    runs[key]++
    if (val($0, "reached") == "1") {
        ok[key]++
        for (c = 1; c <= 10; c++) col[key, c] = col[key, c] " " val($0, name[c])
    }
}
BEGIN { split("time_s stops acc_peak acc_p95 xte_mean xte_p95 xte_max driven_m path_m kept", name, " ") }
END {
    for (i = 1; i <= nk; i++) {
        key = order[i]; split(key, km, " ")
        printf "| %s | %s | %d/%d |", km[1], km[2], ok[key], runs[key]
        for (c = 1; c <= 10; c++) {
            m = median(col[key, c])
            if (c == 2 || c == 10) printf " %s |", m; else printf " %.2f |", m
        }
        printf "\n"
    }
}' "$RESULTS")

doc() {
    cat <<HEAD
## Tracking: polylines against smoothed curves in the LCM demo

\`make bench-track\` (\`tools/bench-tracking.sh\`, $RUNS runs per map and mode; measured by
\`track-report\` from each run's LCM log), on $(date -u +%Y-%m-%d) on $(nproc) cores ($(uname -m)),
a machine shared with other work. \`polylines\`: \`imoabc-plannerd --min-turn-radius 0\`,
the knee's polyline followed by pure pursuit with a stop and a turn in place at every corner
sharper than 0.35 rad. \`curves\`: the daemon's default, the set smoothed with R from the robot
(10 units = 0.1 m on the paper's maps, 0.1 m on the ROS map) and the knee's curve followed with
feed-forward curvature and feedback. Both fronts are the same plan (seed 1); the knee of the
curves' front may be another member than the polylines' knee. Medians over the runs that
reached the goal:

| map | mode | reached | time to goal (s) | stops | peak wheel accel (rad/s²) | p95 wheel accel (rad/s²) | cross-track mean (mm) | cross-track p95 (mm) | cross-track max (mm) | driven (m) | path (m) | kept corners |
|---|---|---|---|---|---|---|---|---|---|---|---|---|
HEAD
    echo "$table"
    cat <<'TAIL'

Time to goal: from the first non-zero wheel command to the daemon's goal-reached status.
Stops: the robot's speed falling below 5 mm/s, after moving faster than 5 cm/s, more than 5 cm
from the goal. Wheel acceleration: the change of a wheel command between consecutive commands,
per control period (20 Hz); the robot's limit is 60 rad/s². Cross-track error: the distance of
the robot's reference point P, at every robot state (50 Hz), from the path it was told to
follow (the curve's straight pieces and arcs, or the polyline), measured from the poses.
Driven: the distance P travelled; path: the length of the path it was sent (the curve's
arcs as arcs); kept corners: those of the curve followed, where the robot stops and turns in
place (a polyline's stops are at its corners sharper than 0.35 rad).
TAIL
}
if [ -n "$OUT" ]; then doc > "$OUT"; echo "bench-tracking: wrote $OUT"; else doc; fi
