#!/usr/bin/env bash
# Install into a scratch prefix and build examples/plan_minimal.c against it
# twice: through pkg-config and through the CMake package. Run from the top.
set -euo pipefail
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
make --no-print-directory install PREFIX="$prefix/usr" >/dev/null
# pkg-config's flags alone must link (the library is static: libm is in Libs).
PKG_CONFIG_PATH="$prefix/usr/lib/pkgconfig" cc -std=c99 -Wall -Wextra -Werror \
    examples/plan_minimal.c $(PKG_CONFIG_PATH="$prefix/usr/lib/pkgconfig" pkg-config --cflags --libs imoabc) \
    -o "$prefix/plan_pc"
"$prefix/plan_pc" | grep -q knee
# Every installed header has its library: collision.h links against
# libimoabc-collision.a and libccd.
cat > "$prefix/collide.c" <<'EOF_C'
#include <imoabc/collision.h>
int main(void)
{
    imoabc_collision_config_t cfg;
    imoabc_collision_config_default(&cfg);
    return 0;
}
EOF_C
cc -std=c99 -Wall -Wextra -Werror -I"$prefix/usr/include" "$prefix/collide.c" \
    -L"$prefix/usr/lib" -limoabc-collision -limoabc $(pkg-config --libs ccd) -lm \
    -o "$prefix/collide"
"$prefix/collide"
# The installed config.h holds the capacities the library was built with:
# a program that defines others would share structs of another layout
# with the library (wrong results, no error), so it must not compile.
if cc -std=c99 -DIMOABC_MAX_PATH_POINTS=256 -I"$prefix/usr/include" -c \
        examples/plan_minimal.c -o "$prefix/mismatch.o" 2>"$prefix/mismatch.err"; then
    echo "install check: a capacity other than the library's compiled" >&2
    exit 1
fi
grep -q "IMOABC_MAX_PATH_POINTS differs from the installed library's" "$prefix/mismatch.err"
# A C++ program links against the C library: the headers declare it
# extern "C" (without, every call was an undefined C++ symbol).
cat > "$prefix/plan.cpp" <<'EOF_CXX'
#include <imoabc/imoabc.h>
#include <imoabc/collision.h>
#include <imoabc/kinematics.h>
#include <imoabc/mapio.h>
#include <imoabc/tracker.h>
int main()
{
    imoabc_abc_config_t cfg;
    imoabc_collision_config_t ccfg;
    imoabc_abc_config_default(&cfg);
    imoabc_collision_config_default(&ccfg);
    return imoabc_abc_config_check(&cfg) == IMOABC_OK ? 0 : 1;
}
EOF_CXX
c++ -std=c++17 -Wall -Wextra -Werror -I"$prefix/usr/include" "$prefix/plan.cpp" \
    -L"$prefix/usr/lib" -limoabc-collision -limoabc $(pkg-config --libs ccd) -lm \
    -o "$prefix/plan_cxx"
"$prefix/plan_cxx"
cmake -S examples/cmake-consumer -B "$prefix/cmake-build" -DCMAKE_PREFIX_PATH="$prefix/usr" >/dev/null
cmake --build "$prefix/cmake-build" >/dev/null
"$prefix/cmake-build/plan_minimal" | grep -q knee
# DESTDIR stages without changing the prefix written into the files.
make --no-print-directory install PREFIX=/usr/local DESTDIR="$prefix/stage" >/dev/null
grep -q '^prefix=/usr/local$' "$prefix/stage/usr/local/lib/pkgconfig/imoabc.pc"
echo "install check: pkg-config, C++ and CMake consumers built and ran"
