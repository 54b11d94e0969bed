#!/bin/sh
# lcm-spy for imoabc: LCM's message monitor with the imoabc types on the
# classpath, so that every message on the imoabc channels is decoded.
#
#   apps/lcm-spy.sh [--lcm-url URL] [--channel-prefix P] [--jar TYPES_JAR]
#                   [other lcm-spy options]
#
# --channel-prefix P  show one robot of a fleet: only the channels whose
#     names start with P (R1_ shows R1_IMOABC_MAP, R1_IMOABC_ROBOT_STATE ...).
#     lcm-spy decodes by the types' fingerprints, not by channel names, so
#     prefixed channels are decoded as the plain ones with or without it;
#     the prefix only selects. P is checked as the programs check theirs
#     (letters, digits, _, - and /, at most 32 characters). Without it every
#     channel of the hub is shown, sorted by name, so each robot's channels
#     stand together. (LCM 1.3's lcm-spy has no filter of its own: this runs
#     apps/spy/PrefixSpy.java, which needs the JDK's java to run a source file.)
#
# The Debian wrapper /usr/bin/lcm-spy does not start on Java 17 (it passes
# -Xincgc), so this calls lcm.spy.Spy directly. Needs the full JRE (not the
# headless one), lcm.jar (liblcm-java) and jchart2d.jar (libjchart2d-java).
# The types jar is built by `make` (build/imoabc-types.jar).
#
# The URL defaults to $LCM_DEFAULT_URL; on a machine without multicast use
# a tcpq hub:  java -cp /usr/share/java/lcm.jar lcm.lcm.TCPService 7700
# and          apps/lcm-spy.sh --lcm-url tcpq://127.0.0.1:7700
set -eu

here=$(cd "$(dirname "$0")" && pwd)
jar="${IMOABC_TYPES_JAR:-$here/../build/imoabc-types.jar}"
lcm_jar="${LCM_JAR:-/usr/share/java/lcm.jar}"
chart_jar="${JCHART2D_JAR:-/usr/share/java/jchart2d.jar}"
url="${LCM_DEFAULT_URL:-}"
prefix=""

die() { echo "lcm-spy.sh: $*" >&2; exit 2; }
need() { [ $# -ge 2 ] || die "$1 needs a value (see --help)"; }

while [ $# -gt 0 ]; do
    case "$1" in
    --lcm-url) need "$@"; url="$2"; shift 2 ;;
    --lcm-url=*) url="${1#--lcm-url=}"; shift ;;
    --channel-prefix) need "$@"; prefix="$2"; shift 2 ;;
    --channel-prefix=*) prefix="${1#--channel-prefix=}"; shift ;;
    --jar) need "$@"; jar="$2"; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) break ;;
    esac
done

# The rule of apps/cli.c (imoabc_cli_check_prefix).
if [ -n "$prefix" ]; then
    [ ${#prefix} -le 32 ] ||
        die "--channel-prefix '$prefix': ${#prefix} characters, at most 32 (every channel name must stay within LCM's 63)"
    case "$prefix" in
    *[!A-Za-z0-9_/-]*)
        die "--channel-prefix '$prefix': a prefix takes letters, digits, _, - and / (LCM reads channel names as regular expressions)" ;;
    esac
fi

for f in "$jar" "$lcm_jar" "$chart_jar"; do
    if [ ! -f "$f" ]; then
        echo "lcm-spy.sh: $f not found (run make, or apt-get install liblcm-java libjchart2d-java)" >&2
        exit 1
    fi
done

cp="$lcm_jar:$chart_jar:$jar"
if [ -n "$prefix" ]; then
    [ $# -eq 0 ] || die "--channel-prefix takes no other lcm-spy options (got '$1')"
    exec java -cp "$cp" "$here/spy/PrefixSpy.java" "$url" "$prefix"
fi
if [ -n "$url" ]; then
    exec java -cp "$cp" lcm.spy.Spy --lcm-url="$url" "$@"
fi
exec java -cp "$cp" lcm.spy.Spy "$@"
