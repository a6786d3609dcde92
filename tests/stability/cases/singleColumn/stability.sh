# Degenerate: a single column of particles (1 x 20) standing against the left wall of a tank: it has no
# interior particle at all, and it collapses.
expect=completesOrDiagnoses
criterion="bounded (garbage checks) OR a clean diagnosis"
shortVersion() { setEntry system/controlDict endTime 0.3; }
fullVersion() { setEntry system/controlDict endTime 2; }
metric() {
    particleTable "$time" | awk '$9 == 0 { n++; if ($3 > top) top = $3 } END { printf "%d fluid particles, the highest at y = %.3g m\n", n, top }'
}
