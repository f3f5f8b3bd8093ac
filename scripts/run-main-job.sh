#!/usr/bin/env bash
# The main job on the built-in phantom: write the abdomen phantom (the paper's 512x512x384)
# as a DICOM series, read it back and describe it.
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/main-job
rm -rf "$out"
mkdir -p "$out"
./build/Applications/tfad/tfad phantom abdomen -o "$out/abdomen-dicom"
./build/Applications/tfad/tfad info "$out/abdomen-dicom"
