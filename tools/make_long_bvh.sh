#!/bin/sh
# make_long_bvh.sh SOURCE.bvh FRAMES OUT.bvh
# Writes a long BVH for whole-process measurements: SOURCE's hierarchy and
# frame time, then FRAMES frame lines taken from SOURCE's frames in turn
# (frame 1, 2, ..., n, 1, 2, ...). Nothing is parsed but the 'Frames:' line,
# which is rewritten; line endings are kept as SOURCE has them.
# The default measurement file: CMU 10_01 (daz-friendly, 132 channels) to
# 60000 frames, about 77 MB. The output is generated, never committed.
set -eu
if [ $# -ne 3 ]; then
    echo "usage: $0 SOURCE.bvh FRAMES OUT.bvh" >&2
    exit 2
fi
source=$1 frames=$2 out=$3
case $frames in
    ''|*[!0-9]*) echo "$0: FRAMES must be a whole number, found '$frames'" >&2; exit 2 ;;
esac
awk -v want="$frames" '
    state == 0 {
        if ($0 ~ /^[ \t]*Frames:/) {
            cr = ($0 ~ /\r$/) ? "\r" : ""
            printf "Frames:\t%d%s\n", want, cr
            next
        }
        print
        if ($0 ~ /^[ \t]*Frame Time:/) state = 1
        next
    }
    $0 !~ /^[ \t\r]*$/ { frame[n++] = $0 }
    END {
        if (state == 0 || n == 0) { print "make_long_bvh: no MOTION frames in the source" > "/dev/stderr"; exit 1 }
        for (i = 0; i < want; i++) print frame[i % n]
    }
' "$source" > "$out.tmp"
mv "$out.tmp" "$out"
