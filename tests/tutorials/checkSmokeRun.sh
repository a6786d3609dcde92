#!/bin/bash
# checkSmokeRun.sh RUN_DIR
# Checks the last time folder of a tutorial that tutorials/Alltest ran (kept in RUN_DIR): it holds as many
# particles as 0/, the same kinds, finite values only, every fluid particle still inside the box of the
# wall and dummy particles (nothing leaked through a wall) and speeds below the free-fall speed from the
# tank's full height. Exit status 77 (skipped) when the solver did not run in that case.
set -u
[ $# -eq 1 ] || { echo "usage: $0 RUN_DIR" >&2; exit 2; }
cd "$1" 2>/dev/null || { echo "FAIL: no run folder $1 (did tutorials.Alltest run?)" >&2; exit 1; }
name=$(basename "$PWD")
fail() { echo "FAIL: $name: $*" >&2; exit 1; }
[ -f log.mpsFoamGPU ] || { echo "SKIP: $name: the solver did not run (no system/mpsSchemes or no solver)"; exit 77; }
latest=$(ls -d [0-9]* 2>/dev/null | sort -g | tail -n 1)
[ -n "$latest" ] && [ "$latest" != 0 ] || fail "no time folder after 0"

entries() { awk 'started && /^\)$/ { exit } started { print } /^[0-9]+$/ { count = $1 } /^\($/ && count != "" { started = 1 }' "$1"; }
for field in positions U p kind; do
    [ -f "$latest/$field" ] || fail "$latest/$field is missing"
    grep -m 1 -x '[0-9]\+' "$latest/$field" | grep -q . || fail "$latest/$field is not an ASCII field file"
done
n0=$(entries 0/positions | wc -l)
n=$(entries "$latest/positions" | wc -l)
[ "$n" -eq "$n0" ] || fail "$latest/positions holds $n particles, 0/ holds $n0"
cmp -s <(entries 0/kind | sort | uniq -c) <(entries "$latest/kind" | sort | uniq -c) || fail "the kinds changed"
for field in positions U p; do
    entries "$latest/$field" | grep -qiE 'nan|inf' && fail "$latest/$field holds non-finite values"
done
dimension=$(sed -n 's/^[[:space:]]*dimension[[:space:]]\{1,\}\([23]\);.*/\1/p' system/blockParticlesDict)
paste -d ' ' <(entries "$latest/positions" | tr -d '()') <(entries "$latest/U" | tr -d '()') \
    <(entries "$latest/kind") | awk -v D="$dimension" -v g=9.81 '
    $7 != 0 { for (k = 1; k <= 3; ++k) { if (!(k in lo) || $k < lo[k]) lo[k] = $k; if (!(k in hi) || $k > hi[k]) hi[k] = $k } ; next }
    { nf++; for (k = 1; k <= 3; ++k) x[nf, k] = $k; speed = sqrt($4 * $4 + $5 * $5 + $6 * $6); if (speed > vmax) vmax = speed }
    END {
        up = (D == 2) ? 2 : 3
        for (i = 1; i <= nf; ++i) for (k = 1; k <= D; ++k)
            if (x[i, k] < lo[k] || x[i, k] > hi[k]) { print "fluid particle at (" x[i,1] " " x[i,2] " " x[i,3] ") left the tank"; exit 1 }
        limit = sqrt(2 * g * (hi[up] - lo[up]))
        if (vmax > limit) { print "fluid speed " vmax " m/s exceeds the free-fall speed " limit " m/s"; exit 1 }
        printf "largest fluid speed %.3g m/s (free-fall bound %.3g m/s)\n", vmax, limit
    }' || fail "$latest: see above"
echo "PASS: $name: time $latest, $n particles"
