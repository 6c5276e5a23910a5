#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR: installs the build to a temporary prefix, moves the prefix elsewhere, and
# uses it as someone without the build tree would: the installed lgmd (its OpenCV plugin, plot script and
# presets found relative to itself), find_package(lgmd) from examples/first_collision, and pkg-config's
# lgmd-core for a program that uses the core alone.
set -euo pipefail
build=$1 source=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/staging" >/dev/null
mv "$tmp/staging" "$tmp/prefix"  # a moved prefix: nothing may point back at where it was installed
p=$tmp/prefix
for f in bin/lgmd lib/liblgmd_core.a lib/liblgmd_link.a lib/liblgmd_link_host.a lib/liblgmd_control.a \
         lib/liblgmd_io.a lib/liblgmd_sim.a lib/lgmd/liblgmd_opencv.so lib/cmake/lgmd/lgmdConfig.cmake \
         lib/cmake/lgmd/lgmdConfigVersion.cmake lib/cmake/lgmd/lgmdTargets.cmake lib/pkgconfig/lgmd-core.pc \
         include/lgmd/core/detector.hpp include/lgmd/io/y4m.hpp include/lgmd/sim/flight.hpp \
         include/lgmd/math/vec.hpp share/lgmd/lgmd_plot.py share/lgmd/flight_sweep.py \
         share/lgmd/presets/sim-camera.toml share/lgmd/presets/real-footage.toml share/lgmd/scenarios/arena.toml share/lgmd/data/manifest.csv \
         share/lgmd/data/synthetic/da.avi; do
  [[ -e $p/$f ]] || fail "$f is not installed"
done
if grep -rq -- "$tmp/staging" "$p/lib/cmake" "$p/lib/pkgconfig"; then fail "the package files name the install path"; fi

cd "$tmp"
lgmd=$p/bin/lgmd
"$lgmd" --version | grep -q '^lgmd ' || fail "lgmd --version"

# The OpenCV plugin the installed lgmd loads is the installed one (the dynamic loader says which file it opens).
LD_DEBUG=files "$lgmd" detect "$p/share/lgmd/data/synthetic/da.avi" --resize 99x72 -q -o da.csv 2>ld.log
grep -q "file=$p/lib/lgmd/liblgmd_opencv.so" ld.log || fail "the installed lgmd did not load $p/lib/lgmd/liblgmd_opencv.so"
first=$(awk -F, 'NR > 1 && $6 == 1 { print $1; exit }' da.csv)
[[ $first == 31 ]] || fail "da.avi: first collision at frame '$first', Table 1 gives 31"

# A preset by name, found in <prefix>/share/lgmd/presets (there is no other place it could come from).
"$lgmd" stimulus approach -o loom.y4m >/dev/null 2>&1
"$lgmd" detect loom.y4m --params sim-camera -q -o loom-preset.csv || fail "--params sim-camera"
# The real-footage preset names its model (lplc2) and warns about the generated approach before contact.
"$lgmd" detect loom.y4m --params real-footage -q -o loom-real.csv || fail "--params real-footage"
awk -F, 'NR > 1 && $6 == 1 { found = 1 } END { exit !found }' loom-real.csv || fail "--params real-footage: no collision on loom.y4m"
if "$lgmd" detect loom.y4m --params no-such-preset -q -o /dev/null 2>err.txt; then fail "an unknown preset was accepted"; fi
grep -q "no preset of that name (presets: .*sim-camera" err.txt || fail "unknown preset message: $(cat err.txt)"
if command -v python3 >/dev/null && python3 -c 'import matplotlib' 2>/dev/null; then
  "$lgmd" plot da.csv -o da.png >/dev/null
  [[ -s da.png ]] || fail "lgmd plot wrote no da.png"
fi

# find_package(lgmd): the example, built against the moved prefix, agrees with the installed lgmd.
cmake -S "$source/examples/first_collision" -B example -G Ninja -DCMAKE_PREFIX_PATH="$p" -DCMAKE_BUILD_TYPE=Release \
  >example-configure.log 2>&1 || { cat example-configure.log; fail "examples/first_collision does not configure"; }
cmake --build example >example-build.log 2>&1 || { cat example-build.log; fail "examples/first_collision does not build"; }
"$lgmd" detect loom.y4m -q -o loom.csv
expected=$(awk -F, 'NR > 1 && $6 == 1 { print $1; exit }' loom.csv)
[[ -n $expected ]] || fail "lgmd detect found no collision in the approach stimulus"
out=$(example/first_collision loom.y4m)
[[ $out == *"first collision at frame $expected" ]] || fail "first_collision printed '$out', lgmd detect says frame $expected"
if example/first_collision nonexistent.y4m 2>err.txt; then fail "first_collision accepted a missing file"; fi

# The version check: an lgmd 9 is not this one.
mkdir -p want9
cat >want9/CMakeLists.txt <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(want9 LANGUAGES CXX)
find_package(lgmd 9.0 CONFIG REQUIRED)
CMAKE
if cmake -S want9 -B want9/build -DCMAKE_PREFIX_PATH="$p" >want9.log 2>&1; then fail "find_package(lgmd 9.0) succeeded"; fi
grep -q "version" want9.log || fail "find_package(lgmd 9.0) failed without naming the version"

# pkg-config's lgmd-core: the core alone, nothing else on the link line.
read -ra libs <<<"$(PKG_CONFIG_PATH=$p/lib/pkgconfig pkg-config --libs lgmd-core)"
((${#libs[@]} == 2)) && [[ ${libs[0]} == -L* && ${libs[1]} == -llgmd_core ]] &&
  [[ $(realpath "${libs[0]#-L}") == "$(realpath "$p/lib")" ]] || fail "pkg-config --libs lgmd-core gave '${libs[*]}'"
# shellcheck disable=SC2046
c++ -std=c++20 -O1 "$source/tests/install/core_only.cpp" -o core_only \
  $(PKG_CONFIG_PATH=$p/lib/pkgconfig pkg-config --cflags --libs lgmd-core) || fail "a core-only program does not build"
./core_only | grep -q "collision" || fail "core_only: $(./core_only)"
echo "install_test: the installed, moved prefix works"
