# A tall column: 10 m of water, 0.5 m wide (l0 = 0.05 m short, 0.025 m full): high pressure, stiff
# pressure equation. Bottom pressure against rho g H at endTime (and its range over the written times,
# to show how it oscillates); pressure-solver iterations reported.
expect=completes
criterion="runs to endTime, bounded; bottom-row pressure at endTime within 2 % of rho g (H - y); every pressure solve reaches its tolerance (iterations reported)"
shortVersion() { setEntry system/controlDict endTime 0.3; setEntry system/controlDict writeInterval 0.05; }
fullVersion() {
    setEntry system/blockParticlesDict spacing 0.025
    setEntry system/controlDict endTime 3
    setEntry system/controlDict writeInterval 0.25
}
metric() {
    local bottom noise mean max unconverged range
    read -r bottom noise < <(hydrostaticPressure "$time" 10)
    range=$(for t in $(ls -d [0-9]* | sort -g | tail -n +2); do hydrostaticPressure "$t" 10; done |
        awk '{ if (NR == 1 || $1 < lo) lo = $1; if (NR == 1 || $1 > hi) hi = $1 } END { printf "[%s, %s] %%", lo, hi }')
    read -r mean max unconverged < <(pressureIterations)
    echo "bottom p error $bottom % (over the written times $range), noise $noise %; pressure iterations mean $mean, max $max, $unconverged solves short of tolerance"
    isTrue "$bottom < 2 && $bottom > -2 && $unconverged == 0"
}
