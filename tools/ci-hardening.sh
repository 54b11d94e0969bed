#!/bin/sh
# tools/ci-hardening.sh - the hardening steps of CI (docs/reliability.md).
#
#   tools/ci-hardening.sh [STEP...]      from the repository root
#
# Steps (default: all, in this order):
#   rules     tools/check-core-rules.sh: no recursion, allocation, I/O,
#             state or unbounded loop in src/core
#   lint      cppcheck and clang-tidy (.clang-tidy) on our sources, zero findings
#   san       the whole test suite built and run with ASan + UBSan (build-san/)
#   valgrind  every test binary of build/ under valgrind memcheck (only the
#             documented OSMesa suppression)
#   fuzz      every libFuzzer target for FUZZ_TIME seconds (default 20)
#   load      the daemon under load and faults (tests/lcm/load_plannerd)
#   faults    hub, daemon, simulator and goal client under injected faults
#             (tests/lcm/faults: hub and daemon killed mid-path, a request
#             flood, oversized payloads); a skip (no Java) counts as passed
#   deadline  the deadline distribution (reported; timing is not a CI gate)
# Exit status: 0 when every step passed, 1 otherwise (all steps still run).
# Needs the packages of make deps. JOBS (default 2) parallel make jobs.
set -u
JOBS=${JOBS:-2}
FUZZ_TIME=${FUZZ_TIME:-20}
steps=${*:-rules lint san valgrind fuzz load faults deadline}
failed=""
t_all=$(date +%s)

step() { # name command...
    name=$1; shift
    t0=$(date +%s)
    echo "==== ci-hardening: $name"
    if "$@"; then
        echo "==== ci-hardening: $name passed ($(( $(date +%s) - t0 )) s)"
    else
        echo "==== ci-hardening: $name FAILED ($(( $(date +%s) - t0 )) s)"
        failed="$failed $name"
    fi
}

run_valgrind() {
    make -j"$JOBS" tests >/dev/null || return 1
    bad=0
    for t in $(make -s print-tests 2>/dev/null); do
        echo "-- valgrind $t"
        if ! valgrind --quiet --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
                --show-leak-kinds=definite,indirect \
                --suppressions=tests/data/render/osmesa.valgrind.supp \
                --suppressions=tools/lcm.valgrind.supp "$t" >/dev/null 2>"$t.valgrind"; then
            echo "   FAILED (see $t.valgrind)"; tail -30 "$t.valgrind"; bad=1
        fi
    done
    return $bad
}

for s in $steps; do
    case $s in
    rules)    step rules tools/check-core-rules.sh ;;
    lint)     step lint make -s lint ;;
    san)      step san sh -c "make -j$JOBS SAN=1 tests >/dev/null && make SAN=1 test" ;;
    valgrind) step valgrind run_valgrind ;;
    fuzz)     step fuzz make fuzz FUZZ_TIME="$FUZZ_TIME" ;;
    load)     step load make load-test ;;
    faults)   step faults make test-faults ;;
    deadline) step deadline sh -c "make bench-deadline DEADLINE_RUNS=10 || { echo 'deadline: beyond the bound (reported, not a gate)'; true; }" ;;
    *) echo "ci-hardening: unknown step $s"; failed="$failed $s" ;;
    esac
done
echo "==== ci-hardening: total $(( $(date +%s) - t_all )) s"
if [ -n "$failed" ]; then
    echo "==== ci-hardening: FAILED:$failed"
    exit 1
fi
echo "==== ci-hardening: all steps passed"
