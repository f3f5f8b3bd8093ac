#!/usr/bin/env bash
# The main job on the built-in phantom: write the abdomen phantom (the paper's 512x512x384)
# as a DICOM series, read it back and describe it, store it losslessly as a .tfad sidecar
# beside the series and describe that.
set -euo pipefail
cd "$(dirname "$0")/.."
tfad=./build/Applications/tfad/tfad
out=out/main-job
rm -rf "$out"
mkdir -p "$out"
"$tfad" phantom abdomen -o "$out/abdomen-dicom"
"$tfad" info "$out/abdomen-dicom"
"$tfad" compress "$out/abdomen-dicom"
"$tfad" info "$out/abdomen-dicom.tfad"
