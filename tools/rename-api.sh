#!/bin/sh
# tools/rename-api.sh - move code written against the old names of the
# search API to the new ones (issue 18). Safe to run again, e.g. after a
# merge brings in code that still uses the old names.
#
#   BOA*: imoabc_boa_stats_t / imoabc_boa_stats() (counts and statistics)
#         are imoabc_boa_stats_t / imoabc_boa_stats(); imoabc_boa_stats()
#         now fills an imoabc_result_t like every search. Only files that
#         still name imoabc_boa_stats_t are old code, so only they change.
#
# Usage: tools/rename-api.sh [DIR...]   (default: the source folders)
set -eu
cd "$(dirname "$0")/.."
dirs=${*:-"src apps tests tools fuzz examples docs include README.md"}

# shellcheck disable=SC2086
files=$(grep -rlE 'imoabc_boa_stats_t' $dirs 2>/dev/null || true)
for f in $files; do
    sed -i -e 's/\bimoabc_boa_result_t\b/imoabc_boa_stats_t/g' \
           -e 's/\bimoabc_boa_result(/imoabc_boa_stats(/g' "$f"
done
