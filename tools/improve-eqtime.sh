#!/bin/sh
# tools/improve-eqtime.sh - the improved default against --paper at equal
# wall time: imoabc-plan with a deadline (and iterations to spare) on the
# bundled maps, 15 seeds, mean Hv and the two-sided rank-sum p (normal
# approximation, ties averaged). Prints a Markdown table; docs/improved.md.
#
#   tools/improve-eqtime.sh [PLAN] [DEADLINES_MS]   (build/bin/imoabc-plan, "10 30")
set -eu
plan=${1:-build/bin/imoabc-plan}
deadlines=${2:-"10 30"}
raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
for d in $deadlines; do
    for m in maps/map1.map maps/map2.map maps/map3.map maps/map4.map; do
        for mode in default paper; do
            flag=""
            [ "$mode" = paper ] && flag=--paper
            for seed in $(seq 1 15); do
                hv=$("$plan" --map "$m" --seed "$seed" --iters 10000 --deadline-ms "$d" $flag |
                     awk '/^Hv/{print $2}')
                echo "$d $(basename "$m" .map) $mode $hv" >> "$raw"
            done
        done
    done
done
python3 - "$raw" <<'PY'
import collections, math, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    d, m, mode, hv = line.split()
    runs[(int(d), m, mode)].append(float(hv))
def ranksum_p(a, b):
    pooled = sorted([(v, 0) for v in a] + [(v, 1) for v in b])
    ranks, i = [0.0] * len(pooled), 0
    while i < len(pooled):
        j = i
        while j + 1 < len(pooled) and pooled[j + 1][0] == pooled[i][0]:
            j += 1
        for k in range(i, j + 1):
            ranks[k] = (i + j) / 2 + 1
        i = j + 1
    r = sum(rk for rk, (v, g) in zip(ranks, pooled) if g == 0)
    n1, n2 = len(a), len(b)
    z = (r - n1 * (n1 + n2 + 1) / 2) / math.sqrt(n1 * n2 * (n1 + n2 + 1) / 12)
    return math.erfc(abs(z) / math.sqrt(2))
print("| deadline | map | default Hv | paper Hv | p |")
print("|---:|---|---:|---:|---:|")
for (d, m, mode) in sorted(k for k in runs if k[2] == "default"):
    a, b = runs[(d, m, "default")], runs[(d, m, "paper")]
    print("| %d ms | %s | %.4f | %.4f | %.2g |" % (d, m, sum(a) / len(a), sum(b) / len(b),
                                                   ranksum_p(a, b)))
PY
