#!/usr/bin/env bash
# examples/custom_vehicle against an installed library: install into a staging prefix, copy the folder out of the
# tree, build it with find_package(vtgear) (and the quarter car once more with pkg-config), run both programs
# without LD_LIBRARY_PATH and compare their output with the answer files of tests/examples/answers.
set -u
build=$1; src=$2; work=$3; python=${4:-python3}
stage=$work/stage
pass=0; fail=0
result() { if [ "$1" -eq 0 ]; then echo "PASS: $2"; pass=$((pass+1)); else echo "FAIL: $2"; fail=$((fail+1)); fi; }
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$stage" > "$work/install.log" 2>&1
result $? "cmake --install into $stage"
test -f "$stage/include/vtgear/coupling.h"
result $? "include/vtgear/coupling.h installed"
cp -r "$src/examples/custom_vehicle" "$work/custom_vehicle" &&
  cmake -S "$work/custom_vehicle" -B "$work/custom_vehicle/build" -DCMAKE_PREFIX_PATH="$stage" > "$work/fp.log" 2>&1 &&
  cmake --build "$work/custom_vehicle/build" >> "$work/fp.log" 2>&1
result $? "examples/custom_vehicle copied out builds with find_package(vtgear) / vtgear::vtgear"
libdir=$(dirname "$(find "$stage" -name 'libvtgear.so' | head -n1)")
cc "$work/custom_vehicle/quarter_car_slab.c" -o "$work/quarter_car_pc" \
  $(PKG_CONFIG_PATH="$libdir/pkgconfig" pkg-config --cflags --libs vtgear) -lm > "$work/pc.log" 2>&1
result $? "quarter_car_slab.c builds with pkg-config"
for prog in "$work/custom_vehicle/build/example_quarter_car_slab" "$work/custom_vehicle/build/example_powered_bogie" \
            "$work/quarter_car_pc"; do
  name=$(basename "$prog"); answer=example_${name#example_}
  [ "$name" = quarter_car_pc ] && answer=example_quarter_car_slab
  (cd "$work" && env -u LD_LIBRARY_PATH -u VTGEAR_DATA_DIR "$prog" > "$work/$name.out" 2> "$work/$name.err")
  result $? "$name runs from the staged installation (no LD_LIBRARY_PATH)"
  "$python" "$src/tests/examples/compare_answer.py" "$src/tests/examples/answers/$answer.txt" "$work/$name.out"
  result $? "$name agrees with tests/examples/answers/$answer.txt"
done
[ $fail -ne 0 ] && tail -n 30 "$work"/*.log "$work"/*.err
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
