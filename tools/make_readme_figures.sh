#!/usr/bin/env bash
# Makes README's pictures into docs/figures/ (not by hand): the plot of a
# script's tracks (hal plot, docs/plot.md) and the viewer's screenshot
# (hal view). Run from the repository's root after building:
#   bash tools/make_readme_figures.sh [BUILD_DIR]
# The plots come from the bundled examples; a figure that needs the corpus
# (../shared/mocap, or $HAL_MOCAP_DIR) is skipped, saying so, when it is absent.
set -euo pipefail
build=${1:-build}
hal="$build/hal"
mocap=${HAL_MOCAP_DIR:-../shared/mocap}
figures=docs/figures
mkdir -p "$figures"

# hal plot: one gait cycle of the hand-written walk's left leg (README, docs/plot.md)
echo "hal plot: examples/walk.hal, action left_leg -> $figures/plot_walk_left_leg.svg" >&2
"$hal" plot examples/walk.hal --action left_leg --track LeftHip.Xrotation LeftKnee.Xrotation LeftAnkle.Xrotation \
    -o "$figures/plot_walk_left_leg.svg" > /dev/null
# hal plot of a capture: CMU 16_15's right knee, analysed (docs/plot.md)
if [ -f "$mocap/cmu-amc/16/16_15.amc" ]; then
    echo "hal plot: cmu-amc/16/16_15.amc, rtibia.rx -> $figures/plot_16_15_rtibia.svg" >&2
    "$hal" plot "$mocap/cmu-amc/16/16_15.amc" --track rtibia.rx -o "$figures/plot_16_15_rtibia.svg" > /dev/null
else
    echo "skipped $figures/plot_16_15_rtibia.svg: no corpus at $mocap" >&2
fi

# hal view: CMU 16_15 and its round trip, overlaid, the right knee's curve shown (README, docs/view.md);
# needs the corpus, and Chromium with playwright-core (.ci/install-deps)
node_modules=${HAL_NODE_MODULES:-$HOME/.cache/hal/node/node_modules}
if [ ! -f "$mocap/cmu-amc/16/16_15.amc" ]; then
    echo "skipped $figures/view_16_15_roundtrip.png: no corpus at $mocap" >&2
elif [ ! -f "$node_modules/playwright-core/package.json" ] || ! command -v chromium > /dev/null; then
    echo "skipped $figures/view_16_15_roundtrip.png: no chromium or no playwright-core in $node_modules (bash .ci/install-deps)" >&2
else
    echo "hal view: cmu-amc/16/16_15.amc --roundtrip -> $figures/view_16_15_roundtrip.png" >&2
    page=$(mktemp --suffix=.html)
    trap 'rm -f "$page"' EXIT
    "$hal" view "$mocap/cmu-amc/16/16_15.amc" --roundtrip -o "$page" > /dev/null
    NODE_PATH="$node_modules" node tools/view_screenshot.mjs "$page" rtibia.rx 0.4 "$figures/view_16_15_roundtrip.png"
fi

echo "done: $figures/" >&2
