#!/bin/sh
# lcm-spy for imoabc: LCM's message monitor with the imoabc types on the
# classpath, so that every message on the imoabc channels is decoded.
#
#   apps/lcm-spy.sh [--lcm-url URL] [--jar TYPES_JAR] [other lcm-spy options]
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

while [ $# -gt 0 ]; do
    case "$1" in
    --lcm-url) url="$2"; shift 2 ;;
    --lcm-url=*) url="${1#--lcm-url=}"; shift ;;
    --jar) jar="$2"; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) break ;;
    esac
done

for f in "$jar" "$lcm_jar" "$chart_jar"; do
    if [ ! -f "$f" ]; then
        echo "lcm-spy.sh: $f not found (run make, or apt-get install liblcm-java libjchart2d-java)" >&2
        exit 1
    fi
done

if [ -n "$url" ]; then
    exec java -cp "$lcm_jar:$chart_jar:$jar" lcm.spy.Spy --lcm-url="$url" "$@"
fi
exec java -cp "$lcm_jar:$chart_jar:$jar" lcm.spy.Spy "$@"
