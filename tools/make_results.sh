#!/usr/bin/env bash
# Regenerates every figure and table of docs/results.md from ../shared/mocap
# (or $HAL_MOCAP_DIR): the paper's evaluation on this corpus. Run from the
# repository's root after building: bash tools/make_results.sh [BUILD_DIR]
# Tables go to docs/results/, figures to docs/figures/.
set -euo pipefail
build=${1:-build}
hal="$build/hal"
mocap=${HAL_MOCAP_DIR:-../shared/mocap}
out=docs/results
figures=docs/figures
mkdir -p "$out" "$figures/compression"
cmu="$mocap/cmu-amc"
flexions=lfemur.rx,rfemur.rx,ltibia.rx,rtibia.rx,lfoot.rx,rfoot.rx

echo "compactness and view-invariance (Figs. 4-5)" >&2
"$hal" measure cvi "$cmu/16/16_15.amc" --joint rtibia --representation internal --states 4 \
    -o "$figures/cvi_16_15_rtibia_internal_4.svg" > "$out/cvi_16_15_rtibia_internal_4.txt"
"$hal" measure cvi "$cmu/16/16_15.amc" --joint rtibia --representation internal --states 2 \
    -o "$figures/cvi_16_15_rtibia_internal_2.svg" > "$out/cvi_16_15_rtibia_internal_2.txt"
"$hal" measure views "$cmu/16/16_15.amc" -o "$figures/views_16_15.svg" > "$out/views_16_15.txt"

echo "reproducibility (Fig. 8)" >&2
"$hal" measure reproducibility --list tools/clips/walks.txt --dof "$flexions" \
    -o "$figures/reproducibility_20_walks.svg" --table "$out/reproducibility_20_walks.md"
# the OpenSim gait file's clinical DOFs against the walks' words (a .mot table, read by measures/opensim_mot.hpp)
"$build/tests/hal_unit_tests" --gtest_filter=ReproducibilityCorpus.OpenSimClinicalDofs --gtest_brief=1 \
    | grep -v -e '^Running main' -e '^\[' > "$out/reproducibility_opensim.txt"

echo "selectivity (Figs. 9-11)" >&2
"$hal" measure selectivity "$cmu/16/16_33.amc" "$cmu/16/16_15.amc" --dof lfemur.rx,rfemur.rx,ltibia.rx,rtibia.rx \
    -o "$figures/selectivity_16_walks.svg" --table "$out/selectivity_16_walks.md"
"$hal" measure selectivity "$cmu/16/16_01.amc" "$cmu/16/16_03.amc" --whole --dof lfemur.rx,rfemur.rx,ltibia.rx,rtibia.rx \
    -o "$figures/selectivity_16_jumps.svg" --table "$out/selectivity_16_jumps.md"
# subject 16's five actions (walks and run: one cycle; jumps: the whole clip), by word
"$build/tests/hal_unit_tests" --gtest_filter=SelectivityCorpus.Subject16ActionsByWord --gtest_brief=1 \
    | grep -v -e '^Running main' -e '^\[' > "$out/selectivity_16_actions.txt"
bvh08="$mocap/cmu-bvh/daz-friendly/08"
"$hal" measure selectivity "$bvh08/08_04.bvh" "$bvh08/08_01.bvh" "$bvh08/08_05.bvh" "$bvh08/08_07.bvh" --skip 1 \
    --cycle-dof lThigh.Xrotation --dof lThigh.Xrotation,rThigh.Xrotation,lShin.Xrotation,rShin.Xrotation \
    -o "$figures/selectivity_08_manners.svg" --table "$out/selectivity_08_manners.md"

echo "reconstructivity (Table 2's errors)" >&2
"$build/tools/hal_compiler_table" > "$out/compiler_table.md"

echo "compression (Table 2, Figs. 14-15)" >&2
"$hal" compress-bench --list tools/clips/stand_ins.txt -q --plots "$figures/compression" -o "$out/compression_stand_ins.md"
"$hal" compress-bench --list tools/clips/walks.txt -q -o "$out/compression_walks.md"
echo "done: $out/ and $figures/" >&2
