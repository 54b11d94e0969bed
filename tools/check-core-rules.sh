#!/bin/sh
# tools/check-core-rules.sh - fail when the core (src/core) breaks the rules
# that make it fit for a robot's onboard computer (docs/reliability.md):
#
#   1. no recursion, direct or mutual: every .c file below src/core (the
#      top level and its rooms: world/, operators/, ...) is compiled with
#      gcc -fcallgraph-info at -O0 (so that nothing is inlined away) and the
#      call graph of all files together must be acyclic; calls through
#      function pointers are refused too, since the graph cannot see them;
#   2. no allocation, stdio or OS calls: the undefined symbols of the
#      objects may only be the core's own functions, libm and the few libc
#      memory/string helpers the compiler emits (memcpy, memset, memmove,
#      memcmp);
#   3. no globals with state: no object has data or bss symbols (constant
#      tables live in read-only sections);
#   4. no loop without a visible bound: no for (;;), while (1), while (true)
#      or do ... while (1); a for loop must state a condition.
#
# Usage: tools/check-core-rules.sh [CORE_DIR]   (default src/core). Needs gcc,
# nm and python3. Exit 0 when clean, 1 with one line per finding otherwise.
set -eu
core=${1:-src/core}
cc=${CC_RULES:-gcc}
top=$(pwd)
case $core in /*) ;; *) core=$top/$core ;; esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT INT TERM

# Objects are named after the file's path below the core (world/grid.c ->
# world__grid.o), so that files of the same name in two rooms stay apart.
find "$core" -name '*.c' | sort > "$work/sources"
while read -r f; do
    b=$(echo "${f#"$core"/}" | sed 's|/|__|g; s|\.c$||')
    (cd "$work" && $cc -std=c99 -O0 -fcallgraph-info -I"$top/include" -I"$top/src" \
        -c "$f" -o "$b.o") || { echo "core-rules: cannot compile $f"; exit 1; }
done < "$work/sources"

python3 - "$work" "$core" <<'PY'
import glob, os, re, subprocess, sys

work, core = sys.argv[1], sys.argv[2]
bad = []

# ---- 1. the call graph must be acyclic and direct ----
edges, defined = {}, set()
node_re = re.compile(r'^node: \{ title: "([^"]+)"')
edge_re = re.compile(r'^edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)" label: "([^"]+)"')
for ci in glob.glob(os.path.join(work, "*.ci")):
    for line in open(ci):
        m = node_re.match(line)
        if m:
            defined.add(m.group(1))
        m = edge_re.match(line)
        if m:
            src, dst, where = m.groups()
            if dst == "__indirect_call":
                bad.append("%s: call through a function pointer in %s" % (where, src))
            edges.setdefault(src, []).append((dst, where))
# Iterative DFS (colour marking) over defined functions only.
WHITE, GREY, BLACK = 0, 1, 2
colour = dict.fromkeys(defined, WHITE)
for root in sorted(defined):
    if colour[root] != WHITE:
        continue
    stack = [(root, iter(edges.get(root, [])))]
    colour[root] = GREY
    path = [root]
    while stack:
        fn, it = stack[-1]
        nxt = next(it, None)
        if nxt is None:
            colour[fn] = BLACK
            stack.pop()
            path.pop()
            continue
        dst, where = nxt
        if dst not in colour:
            continue  # external: libm, libc helpers (checked below)
        if colour[dst] == GREY:
            cyc = path[path.index(dst):] + [dst]
            bad.append("%s: recursion %s" % (where, " -> ".join(c.split(":")[-1] for c in cyc)))
        elif colour[dst] == WHITE:
            colour[dst] = GREY
            stack.append((dst, iter(edges.get(dst, []))))
            path.append(dst)

# ---- 2. and 3. what the objects import and what state they keep ----
LIBM = set("""sqrt sqrtf floor floorf ceil ceilf fabs fabsf exp expf log logf log2 log10 pow powf
sin sinf cos cosf tan atan atan2 atan2f asin acos hypot hypotf fmin fminf fmax fmaxf fmod fmodf
remainder remainderf round roundf lround llround trunc truncf nearbyint rint lrint ldexp frexp modf copysign cbrt expm1
log1p isnan isinf""".split())
LIBC_OK = set("memcpy memset memmove memcmp".split())
for obj in sorted(glob.glob(os.path.join(work, "*.o"))):
    out = subprocess.run(["nm", obj], capture_output=True, text=True, check=True).stdout
    src = os.path.relpath(os.path.join(core, os.path.basename(obj)[:-2].replace("__", "/") + ".c"))
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[0] == "U":
            sym = parts[1]
            if sym.startswith("imoabc_") or sym in LIBM or sym in LIBC_OK:
                continue
            if sym.startswith("__") and sym.endswith("_chk"):
                sym = sym[2:-4]
            bad.append("%s: calls %s (not libm; the core allocates nothing and has no I/O)" % (src, sym))
        elif len(parts) == 3 and parts[1] in "bBdDCgGsS":
            bad.append("%s: global with state: %s" % (src, parts[2]))

# ---- 4. loops with a visible bound ----
loop_re = re.compile(r'\bfor\s*\([^;]*;\s*;|\bwhile\s*\(\s*(1|true|TRUE)\s*\)')
sources = sorted(glob.glob(os.path.join(core, "**", "*.c"), recursive=True))
for f in sources:
    text = open(f).read()
    f = os.path.relpath(f)
    text = re.sub(r'/\*.*?\*/', lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r'//[^\n]*', '', text)
    for n, line in enumerate(text.split("\n"), 1):
        if loop_re.search(line):
            bad.append("%s:%d: loop without a visible bound: %s" % (f, n, line.strip()))

for b in bad:
    print("core-rules: " + b)
if bad:
    print("core-rules: %d finding(s)" % len(bad))
    sys.exit(1)
print("core-rules: %d files, %d functions: no recursion, no allocation or I/O, no state, bounded loops"
      % (len(sources), len(defined)))
PY
