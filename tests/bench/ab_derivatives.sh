#!/usr/bin/env bash
# A/B benchmark of the coupled plant's generated derivatives: the plant of git revision A against
# the working tree's (B), both linked into one binary and timed in alternating blocks, so that a
# noisy shared machine slows both alike (tests/model_bench's figures move by half within minutes).
#   tests/bench/ab_derivatives.sh REV_A               e.g. 9885d37
#   FLAGS_A="" FLAGS_B="..." tests/bench/ab_derivatives.sh REV_A
# FLAGS_A / FLAGS_B: extra compiler flags per side (default: the build's scheduling flags on both;
# FLAGS_A="" gives revision A the flags it was built with before -fschedule-insns -fsched-pressure).
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -eq 1 ] || { sed -n 2,9p "$0"; exit 2; }
rev=$1
sched="-fschedule-insns -fsched-pressure"
flags_a=${FLAGS_A-$sched}
flags_b=${FLAGS_B-$sched}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
common=(-std=c++20 -O2 -DNDEBUG -march=x86-64-v3 -fno-math-errno -ffp-contract=fast -DVMSIM_LIBMVEC)
side() {  # side NAME SOURCE HEADER FLAGS: the plant in namespace plant_NAME
  mkdir -p "$work/$1/plant"
  sed "s/namespace vmsim::gen::plant {/namespace vmsim::gen::plant_$1 {/" "$3" > "$work/$1/plant/plant.h"
  sed "s/namespace vmsim::gen::plant {/namespace vmsim::gen::plant_$1 {/" "$2" > "$work/$1/plant.cpp"
  # shellcheck disable=SC2086
  g++ "${common[@]}" $4 -I "$work/$1" -I generated -c "$work/$1/plant.cpp" -o "$work/$1.o"
}
git show "$rev:generated/plant/plant.cpp" > "$work/a.cpp"
git show "$rev:generated/plant/plant.h" > "$work/a.h"
side a "$work/a.cpp" "$work/a.h" "$flags_a"
side b generated/plant/plant.cpp generated/plant/plant.h "$flags_b"
g++ "${common[@]}" -I generated -c generated/plant/plant.cpp -o "$work/ref.o"  # initialize() for the state
g++ "${common[@]}" -I generated tests/bench/ab_derivatives_main.cpp "$work/a.o" "$work/b.o" "$work/ref.o" -lmvec \
  -o "$work/ab"
echo "A = $rev ($flags_a), B = working tree ($flags_b)"
"$work/ab"
