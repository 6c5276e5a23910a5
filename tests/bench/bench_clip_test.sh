#!/usr/bin/env bash
# bench_clip on a small generated clip: prints a positive time per frame and the same checksum as `lgmd detect`'s
# K column, reading the frames in place or (--copy) copying them, and refuses bad arguments and bad files with one
# line and a non-zero exit.
# Usage: bench_clip_test.sh BENCH_CLIP LGMD
set -euo pipefail
bench=$1
lgmd=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
clip="$dir/clip.y4m"
{
  printf 'YUV4MPEG2 W16 H12 F25:1 Ip A1:1 Cmono\n'
  for f in 0 1 2 3; do
    printf 'FRAME\n'
    head -c 192 /dev/urandom
  done
} >"$clip"
want=$("$lgmd" detect "$clip" -q | awk -F, 'NR > 1 {k += $2} END {printf "%.6g", k}')
for mode in "read in place|" "copied|--copy"; do
  IFS='|' read -r name flag <<<"$mode"
  out=$("$bench" "$clip" --repeat 3 ${flag:+"$flag"})
  echo "$out"
  grep -Eq "^core alone, 4 frames of 16x12 in memory \\($name\\), 3 runs: [0-9]+[.][0-9]{2} us per frame fastest" <<<"$out"
  got=$(sed -E 's/.*checksum ([^)]*)\).*/\1/' <<<"$out")
  [[ "$got" == "$want" ]] || { echo "checksum $got, lgmd detect's K sum $want"; exit 1; }
done
# --resize area-averages the frames first (through the OpenCV plugin, as lgmd detect --resize does).
"$bench" "$clip" --repeat 1 --resize 8x6 | grep -Eq '^core alone, 4 frames of 8x6 in memory \(read in place\)'

expect_fail() {  # expect_fail CODE ARGS...: exit CODE and one line on stderr
  local code=$1 rc=0
  shift
  "$bench" "$@" 2>"$dir/err" >/dev/null || rc=$?
  [[ $rc == "$code" && $(wc -l <"$dir/err") == 1 ]] || { echo "bench_clip $*: exit $rc, stderr:"; cat "$dir/err"; exit 1; }
}
expect_fail 2
expect_fail 2 "$clip" --repeat 0
expect_fail 2 "$clip" --repeat x
expect_fail 1 "$clip" --resize 0x6
expect_fail 1 "$dir/missing.y4m"
head -c 100 "$clip" >"$dir/short.y4m"
expect_fail 1 "$dir/short.y4m"
echo ok
