#!/bin/sh
# tools/rename-api.sh - move code written against the old names of the
# search API to the new ones (issue 18). Safe to run again, e.g. after a
# merge brings in code that still uses the old names.
#
#   BOA*: imoabc_boa_result_t / imoabc_boa_result() (counts and statistics)
#         are imoabc_boa_stats_t / imoabc_boa_stats(); imoabc_boa_result()
#         now fills an imoabc_result_t like every search. Only files that
#         still name imoabc_boa_result_t are old code, so only they change.
#
#   IMO-ABC: its names say their algorithm, like imoabc_nsga2_* and
#         imoabc_boa_*: include/imoabc/planner.h is imoabc/abc.h;
#         imoabc_t, imoabc_config_t, imoabc_source_t are imoabc_abc_t,
#         imoabc_abc_config_t, imoabc_abc_source_t; imoabc_config_default /
#         _check are imoabc_abc_config_default / _check; imoabc_planner_X
#         (init, seed, step, run, phase, result, progress, size) is
#         imoabc_abc_X; imoabc_workspace_size is imoabc_abc_workspace_size.
#         No old names are kept. (imoabc_planner_status_t, an LCM type of
#         the daemon, is not IMO-ABC's and keeps its name.)
#
# Usage: tools/rename-api.sh [DIR...]   (default: the source folders)
set -eu
cd "$(dirname "$0")/.."
dirs=${*:-"src apps tests tools fuzz examples docs include README.md lcmtypes cmake mk packaging CMakeLists.txt Makefile"}

# shellcheck disable=SC2086
files=$(grep -rlE 'imoabc_boa_result_t' $dirs 2>/dev/null | grep -v '^tools/rename-api\.sh$' || true)
for f in $files; do
    sed -i -e 's/\bimoabc_boa_result_t\b/imoabc_boa_stats_t/g' \
           -e 's/\bimoabc_boa_result(/imoabc_boa_stats(/g' "$f"
done

if [ -f include/imoabc/planner.h ] && [ ! -f include/imoabc/abc.h ]; then
    git mv include/imoabc/planner.h include/imoabc/abc.h 2>/dev/null ||
        mv include/imoabc/planner.h include/imoabc/abc.h
fi
# shellcheck disable=SC2086
files=$(grep -rlE 'imoabc/planner\.h|IMOABC_PLANNER_H|\bimoabc_(t|config_t|source_t|config_default|config_check|workspace_size)\b|\bimoabc_planner_(init|seed|step|run|phase|result|progress|size)\b' \
        $dirs 2>/dev/null | grep -v '^tools/rename-api\.sh$' || true)
for f in $files; do
    sed -i -E \
        -e 's#imoabc/planner\.h#imoabc/abc.h#g' \
        -e 's/\bIMOABC_PLANNER_H\b/IMOABC_ABC_H/g' \
        -e 's/\bimoabc_t\b/imoabc_abc_t/g' \
        -e 's/\bimoabc_config_t\b/imoabc_abc_config_t/g' \
        -e 's/\bimoabc_source_t\b/imoabc_abc_source_t/g' \
        -e 's/\bimoabc_config_(default|check)\b/imoabc_abc_config_\1/g' \
        -e 's/\bimoabc_workspace_size\b/imoabc_abc_workspace_size/g' \
        -e 's/\bimoabc_planner_(init|seed|step|run|phase|result|progress|size)\b/imoabc_abc_\1/g' \
        "$f"
done
