#!/usr/bin/env bash
# The main job on the built-in phantom: write the abdomen phantom (the paper's 512x512x384) as
# a DICOM series, describe it, store it losslessly as a .tfad sidecar beside the series, render
# it from the sidecar in full and at what the TF and the viewpoint select, then run the
# experiment (every scheme at every ratio, measured) and write its report.
set -euo pipefail
cd "$(dirname "$0")/.."
tfad=./build/Applications/tfad/tfad
out=out/main-job
tf=ExampleData/TransferFunctions/abdomen.json
view=(--tf "$tf" --zoom 1.5 --azimuth 30 --elevation 15)
rm -rf "$out"
mkdir -p "$out"
"$tfad" phantom abdomen -o "$out/abdomen-dicom"
"$tfad" info "$out/abdomen-dicom"
"$tfad" compress "$out/abdomen-dicom"
"$tfad" info "$out/abdomen-dicom.tfad"
"$tfad" render "$out/abdomen-dicom.tfad" "${view[@]}" --scheme full -o "$out/full.exr"
"$tfad" render "$out/abdomen-dicom.tfad" "${view[@]}" --scheme fast --ratio 15 -o "$out/fast-15.exr"
echo "== fast-15 against full"
"$tfad" diff "$out/full.exr" "$out/fast-15.exr" -o "$out/fast-15-deltaE.png"
echo "== experiment (40 to 80 minutes on 2 cores: 5 timing rounds, up to 10 on a busy machine)"
"$tfad" experiment "$out/abdomen-dicom.tfad" "${view[@]}" --ratios 4,8,15,30,60,120 -o "$out/report"
