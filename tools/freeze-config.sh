#!/bin/sh
# freeze-config.sh CPP SRC DEST: write DEST, the config.h to install, from
# SRC with the capacities the library was built with (as CPP, the build's
# preprocessor command with its flags, expands them) as its defaults, and a
# check that refuses other values at compile time. The structs a program
# shares with the library are sized by these macros, so a program built
# with other values would pass the library arrays of another layout and
# get wrong results, not an error.
set -eu
cpp=$1
src=$2
dest=$3
names=$(sed -n 's/^#define \(IMOABC_MAX_[A-Z_]*\) .*/\1/p' "$src")
tmp="$dest.tmp"
cp "$src" "$tmp"
checks=""
for n in $names; do
    v=$(printf '#include "imoabc/config.h"\n%s\n' "$n" | $cpp -E -P - | tail -n 1)
    case $v in
    *[!0-9A-Za-z\ \(\)\*L]*|"") echo "freeze-config: $n expands to '$v'" >&2; exit 1 ;;
    esac
    sed -i "s|^#define $n .*|#define $n $v|" "$tmp"
    checks="$checks#if $n != $v\n#error \"imoabc: $n differs from the installed library's, $v: rebuild the library with it\"\n#endif\n"
done
{
    sed '$d' "$tmp"
    printf '\n/* As installed: the library was built with the values above. */\n'
    printf "$checks"
    printf '\n'
    tail -n 1 "$tmp"
} > "$dest"
rm -f "$tmp"
