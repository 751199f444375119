#!/usr/bin/env bash
# A/B benchmark of the coupled plant's generated derivatives: the plant of git revision A against
# the working tree's or revision B's, both linked into one binary and timed in alternating blocks,
# so that a noisy shared machine slows both alike (tests/model_bench's figures move by half within
# minutes). Each side uses its own revision's headers and its own parameters and derived values.
#   tests/bench/ab_derivatives.sh REV_A [REV_B]       e.g. f13c203, or HEAD~1 HEAD
#   AB_FN=outputs tests/bench/ab_derivatives.sh REV_A   times outputs_raw instead of derivatives_raw
#   FLAGS_A="" FLAGS_B="..." tests/bench/ab_derivatives.sh REV_A
# FLAGS_A / FLAGS_B: extra compiler flags per side (default: the build's scheduling flags on both;
# FLAGS_A="" gives revision A the flags it was built with before -fschedule-insns -fsched-pressure).
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -eq 1 ] || [ $# -eq 2 ] || { sed -n 2,11p "$0"; exit 2; }
rev=$1
rev_b=${2-}
sched="-fschedule-insns -fsched-pressure"
flags_a=${FLAGS_A-$sched}
flags_b=${FLAGS_B-$sched}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
common=(-std=c++20 -O2 -DNDEBUG -march=x86-64-v3 -fno-math-errno -ffp-contract=off -DVMSIM_LIBMVEC)
side() {  # side NAME SOURCE HEADER FLAGS INCLUDE: the plant in namespace plant_NAME
  mkdir -p "$work/$1/plant"
  sed "s/namespace vmsim::gen::plant {/namespace vmsim::gen::plant_$1 {/" "$3" > "$work/$1/plant/plant.h"
  sed "s/namespace vmsim::gen::plant {/namespace vmsim::gen::plant_$1 {/" "$2" > "$work/$1/plant.cpp"
  # shellcheck disable=SC2086
  g++ "${common[@]}" $4 -I "$work/$1" -I "$5" -c "$work/$1/plant.cpp" -o "$work/$1.o"
  local batch=${2%.cpp}_batch4.cpp  # the batched forms, where the revision has them
  if [ -f "$batch" ]; then
    sed "s/namespace vmsim::gen::plant {/namespace vmsim::gen::plant_$1 {/" "$batch" > "$work/$1/plant_batch4.cpp"
    # shellcheck disable=SC2086
    g++ "${common[@]}" $4 -I "$work/$1" -I "$5" -c "$work/$1/plant_batch4.cpp" -o "$work/$1_batch4.o"
  fi
}
checkout() {  # checkout REV DIR: the revision's plant and shared headers
  mkdir -p "$2/plant"
  for f in vmsim_model.h vmsim_lanes.h plant/plant.h plant/plant.cpp plant/plant_batch4.cpp; do
    git show "$1:generated/$f" > "$2/$f" 2>/dev/null || rm -f "$2/$f"
  done
  [ -s "$2/plant/plant.cpp" ] || { echo "ab_derivatives: no generated/plant/plant.cpp in $1" >&2; exit 2; }
}
checkout "$rev" "$work/gen_a"
side a "$work/gen_a/plant/plant.cpp" "$work/gen_a/plant/plant.h" "$flags_a" "$work/gen_a"
if [ -n "$rev_b" ]; then
  checkout "$rev_b" "$work/gen_b"
  side b "$work/gen_b/plant/plant.cpp" "$work/gen_b/plant/plant.h" "$flags_b" "$work/gen_b"
else
  side b generated/plant/plant.cpp generated/plant/plant.h "$flags_b" generated
fi
g++ "${common[@]}" -I generated tests/bench/ab_derivatives_main.cpp "$work"/[ab].o $(ls "$work"/[ab]_batch4.o 2>/dev/null) -lmvec -o "$work/ab"
echo "A = $rev ($flags_a), B = ${rev_b:-working tree} ($flags_b)"
"$work/ab" ${AB_FN:+"$AB_FN"}
