#!/bin/bash
# An A/B round on the GPU machine in one short call, the most important checks first, so that a call
# cut short still brings back what matters (bench/README.md, "A round on the GPU machine").
#
#   bash .gpu/bin/run-gpu-ab-round.sh $OUT    copied into the carried folder's bin/ (.gpu/bin, beside the
#                                             tree's root, which gpuTests takes its tutorials from):
#     bin/gpuTests bin/mpsBench             the candidate build (B, e.g. main + a branch)
#     bin/gpuTests-main bin/mpsBench-main   main's build (A)
#     lib/                                  libstdc++/libgomp when the device lacks them
# Order: B's gpuTests, A's and B's paper series (B in both storage orders), racecheck of B's 2D steps,
# A's gpuTests, B's benchmark of every series (both storage orders, 5 steps).
out=$1; cd "$(dirname "$0")/.."; export PATH=$PWD/bin:$PATH
(ldd bin/gpuTests | grep -q "not found") && export LD_LIBRARY_PATH=$PWD/lib
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader
export MPS_SOURCE_DIR=$(cd .. && pwd)
s=$(date +%s); timeout 80 bin/gpuTests -d yes > $out/gpuTests.log 2>&1; echo "gpuTests (B) rc $? $(( $(date +%s)-s )) s"; tail -2 $out/gpuTests.log; grep -B3 -A14 FAILED $out/gpuTests.log | head -30
timeout 25 bin/mpsBench-main -series paper -steps 30 -noCpu -out $out/paper-A.txt > $out/paper-A.log 2>&1; echo "A paper rc $?"; cut -c1-175 $out/paper-A.txt | grep -v "^#"
timeout 35 bin/mpsBench -series paper -steps 30 -noCpu -gpuOrder both -out $out/paper-B.txt > $out/paper-B.log 2>&1; echo "B paper rc $?"; cut -c1-175 $out/paper-B.txt | grep -v "^#"
timeout 35 compute-sanitizer --tool racecheck bin/gpuTests "[2D][steps]" > $out/racecheck.log 2>&1; echo "racecheck rc $?"; tail -3 $out/racecheck.log
s=$(date +%s); timeout 60 bin/gpuTests-main -d yes > $out/gpuTests-main.log 2>&1; echo "gpuTests-main (A) rc $? $(( $(date +%s)-s )) s"; tail -2 $out/gpuTests-main.log; grep -B3 -A14 FAILED $out/gpuTests-main.log | head -20
timeout 60 bin/mpsBench -steps 5 -noCpu -gpuOrder both -out $out/bench.txt > $out/mpsBench.log 2>&1; echo "bench rc $?"; cut -c1-175 $out/bench.txt | grep -v "^#"
