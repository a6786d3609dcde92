# Degenerate: one fluid particle on the floor of a tank (number density far below n0: a free-surface
# particle with no pressure of its own).
expect=completesOrDiagnoses
criterion="bounded (garbage checks) OR a clean diagnosis"
shortVersion() { setEntry system/controlDict endTime 0.2; }
fullVersion() { setEntry system/controlDict endTime 2; }
metric() {
    particleTable "$time" | awk '$9 == 0 { printf "the particle at (%.4g %.4g), speed %.3g m/s\n", $2, $3, sqrt($5 * $5 + $6 * $6) }'
}
