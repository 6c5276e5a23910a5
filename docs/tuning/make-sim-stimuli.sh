#!/bin/sh
# Renders the labelled clip set that presets/sim-camera.toml is fitted on: the simulator's camera
# (99x72, 70 degrees, 30 fps; the `lgmd stimulus` defaults), 20 approaches and 20 clips of self-motion or
# passing objects that must not alarm (translations, yaw rotations over a textured panorama, static scenes).
# Usage: docs/tuning/make-sim-stimuli.sh LGMD OUT_DIR
set -eu
LGMD=$1
OUT=$2
mkdir -p "$OUT"
tex="--background-kind textured --texture-contrast 50"
i=0
for speed in 0.6 0.8 1.0 1.2 1.5; do
  for variant in dark light dark-offset textured; do
    i=$((i + 1))
    case $variant in
      dark) extra="--polarity dark" ;;
      light) extra="--polarity light" ;;
      dark-offset) extra="--polarity dark --offset-x 0.3" ;;
      textured) extra="$tex --foreground 40 --background 130" ;;
    esac
    # shellcheck disable=SC2086
    "$LGMD" stimulus approach -d 3.5 -v "$speed" -l 0.25 --seed "$i" $extra -o "$OUT/approach-$i.y4m"
  done
done
for k in 1 2 3 4 5 6 7; do
  speed=$(echo "$k" | awk '{print 0.5 + 0.25 * $1}')
  # shellcheck disable=SC2086
  "$LGMD" stimulus translate -d 1.5 -v "$speed" --seed "$((100 + k))" $tex --foreground 40 --background 130 \
    -o "$OUT/translate-$k.y4m"
done
for k in 1 2 3 4 5 6 7; do
  rate=$(echo "$k" | awk '{print 15 * $1}')
  "$LGMD" stimulus rotation --yaw-rate "$rate" --seed "$((200 + k))" --background 130 --texture-contrast 50 \
    -o "$OUT/rotation-$k.y4m"
done
for k in 1 2 3 4 5 6; do
  # shellcheck disable=SC2086
  "$LGMD" stimulus static --seed "$((300 + k))" $tex --background 130 --noise "$k" -o "$OUT/static-$k.y4m"
done
