#!/usr/bin/env bash
# The main job on the built-in phantom, in about two and a half minutes on 2 cores: write the abdomen
# phantom (the paper's 512x512x384) as a DICOM series, describe it, store it losslessly as a
# .tfad sidecar beside the series, render it from the sidecar in full and at Fast 15:1 and
# compare the two, then measure what accuracy costs in time: full, virtually lossless, HQ, Fast,
# RecE, Uni and WQ at 8, 15 and 30:1, 256x256 images, 3 timing rounds (medians with the fastest
# and slowest round), and write the report.
#
#   run-main-job.sh [--out DIR] [--rounds N]    (defaults: out/main-job, 3; TFAD_EXECUTABLE names the tfad to run)
#
# The full experiment (every scheme and variant at 4 to 120:1, 512x512, 5 to 10 rounds, the
# renderer sweep; about 40 minutes on 2 cores) is one command:
#   tfad experiment out/main-job/abdomen-dicom.tfad --tf ExampleData/TransferFunctions/abdomen.json \
#     --zoom 1.5 --azimuth 30 --elevation 15 --ratios 4,8,15,30,60,120 -o out/full-experiment
set -euo pipefail
cd "$(dirname "$0")/.."
tfad=${TFAD_EXECUTABLE:-./build/Applications/tfad/tfad}
out=out/main-job
rounds=3
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) out=$2; chosen_out=1; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    *) echo "run-main-job.sh: unknown argument $1 (use --out DIR, --rounds N)" >&2; exit 2 ;;
  esac
done
tf=ExampleData/TransferFunctions/abdomen.json
view=(--tf "$tf" --zoom 1.5 --azimuth 30 --elevation 15)
# The default folder is the main job's own and is replaced; a chosen one must be new or empty.
if [[ -n "${chosen_out:-}" && -e "$out" && -n "$(ls -A "$out")" ]]; then
  echo "run-main-job.sh: $out exists and is not empty; choose a new folder" >&2
  exit 2
fi
if [[ -z "${chosen_out:-}" ]]; then
  rm -rf "$out"
fi
mkdir -p "$out"
"$tfad" phantom abdomen -o "$out/abdomen-dicom"
"$tfad" info "$out/abdomen-dicom"
"$tfad" compress "$out/abdomen-dicom"
"$tfad" info "$out/abdomen-dicom.tfad"
"$tfad" render "$out/abdomen-dicom.tfad" "${view[@]}" --scheme full -o "$out/full.exr"
"$tfad" render "$out/abdomen-dicom.tfad" "${view[@]}" --scheme fast --ratio 15 -o "$out/fast-15.exr"
echo "== fast-15 against full"
"$tfad" diff "$out/full.exr" "$out/fast-15.exr" -o "$out/fast-15-deltaE.png"
echo "== experiment: what accuracy costs in time (about 2 minutes on 2 cores: $rounds rounds of 15 runs)"
"$tfad" experiment "$out/abdomen-dicom.tfad" "${view[@]}" --schemes hq,fast,rece,uni,wq --ratios 8,15,30 \
  --size 256 --repeats "$rounds" --most-repeats "$rounds" --no-sweep --no-occlusion-gain -o "$out/report"
echo "== report: $out/report/index.html"
