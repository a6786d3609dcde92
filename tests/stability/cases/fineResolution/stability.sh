# Fine resolution: the dam break at a/l0 = 60 (short, 7200 fluid particles) and a/l0 = 200 (full, 80000),
# a few steps: how many pressure iterations a step takes, and whether the solve converges.
geometry=damBreak2D
expect=completes
criterion="runs to endTime, bounded; every pressure solve reaches tolerance 1e-8 within maxIter 2000 (iterations reported)"
fineVersion() {
    setEntry system/blockParticlesDict spacing "$1"
    setEntry system/controlDict maxDeltaT 2e-4
    setEntry system/controlDict endTime "$2"
    setEntry system/controlDict writeInterval "$2"
}
shortVersion() { fineVersion 0.00243333333333333 2e-3; }  # a/60, 10 steps
fullVersion() { fineVersion 0.00073 4e-3; }              # a/200, 20 steps
metric() {
    local mean max unconverged
    read -r mean max unconverged < <(pressureIterations)
    echo "a/l0 = $(awk -v l0="$(caseSpacing)" 'BEGIN { printf "%.0f", 0.146 / l0 }'), pressure iterations mean $mean, max $max, $unconverged solves short of tolerance"
    [ "$unconverged" -eq 0 ]
}
