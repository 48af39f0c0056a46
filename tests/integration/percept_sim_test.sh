#!/bin/sh
# percept-sim as a user meets it: the same seed gives byte-identical
# datasets (whatever the number of threads), the VOC files and the manifest
# agree, and the calibration map keeps only what each tilt sees.
set -eu
sim="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sim" --help | grep -q "calibration-map"
"$sim" dataset --out "$tmp/a" --count 12 --set threads=1 2>/dev/null
"$sim" dataset --out "$tmp/b" --count 12 --set threads=2 2>/dev/null
diff -r "$tmp/a" "$tmp/b"
"$sim" dataset --out "$tmp/c" --count 12 --set seed=2 2>/dev/null
if diff -rq "$tmp/a/JPEGImages" "$tmp/c/JPEGImages" >/dev/null; then echo "another seed gave the same images"; exit 1; fi
[ "$(ls "$tmp/a/JPEGImages" | wc -l)" -eq 12 ]
[ "$(wc -l < "$tmp/a/manifest.jsonl")" -eq 12 ]
[ "$(wc -l < "$tmp/a/ImageSets/Main/all.txt")" -eq 12 ]
voc=$(cat "$tmp"/a/Annotations/*.xml | grep -c "<object>")
json=$(grep -o '"kind"' "$tmp/a/manifest.jsonl" | wc -l)
[ "$voc" -eq "$json" ] || { echo "VOC has $voc objects, the manifest $json"; exit 1; }
"$sim" calibration-map --out "$tmp/cal" --no-images --tilts 65 2>/dev/null
# At 65 degrees of tilt the camera sees only the nearest rows of the map.
awk -F, 'NR > 1 && $4 > 40 { far++ } NR > 1 { n++ } END { if (n == 0 || far > 0) { print n " rows, " far " beyond 40 cm"; exit 1 } }' "$tmp/cal/evaluation.csv"
if "$sim" dataset 2>/dev/null; then echo "ran without --out"; exit 1; fi
echo "percept-sim test passed"
