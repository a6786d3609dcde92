# High viscosity, nu = 1e-2 m^2/s, in still water (tank2D, l0 = 0.01 m), adjustTimeStep on with maxDeltaT
# above the viscous limit: the viscous limit 0.2 l0^2/nu = 2e-3 s must govern the step (the gravity limit
# sqrt(maxCo l0/g) is 1.4e-2 s, the water is at rest), and the run must stay bounded.
geometry=tank2D
expect=completes
viscosity=1e-2
criterion="runs to endTime, bounded; no logged deltaT above 0.2 l0^2/nu (relative 1e-9), and at least 90 % of the steps equal to it (relative 1e-6; the rest are shortened to land on write times)"
viscousVersion() {
    setEntry constant/transportProperties nu "$viscosity"
    setEntry system/controlDict maxDeltaT 1e-2
    setEntry system/controlDict endTime "$1"
    setEntry system/controlDict writeInterval "$2"
}
shortVersion() { viscousVersion 0.2 0.1; }
fullVersion() { viscousVersion 5 0.5; }
metric() {
    grep '^deltaT = ' log.mpsFoamGPU | awk -v limit="$(awk -v l0="$(caseSpacing)" -v nu="$viscosity" 'BEGIN { print 0.2 * l0 * l0 / nu }')" '
        { n++; if ($3 > max) max = $3; if ((($3 - limit) / limit) ^ 2 < 1e-12) equal++ }
        END {
            printf "viscous limit %g s; %d of %d steps at it, largest deltaT %g s\n", limit, equal, n, max
            exit !(n > 0 && max <= limit * (1 + 1e-9) && equal >= 0.9 * n)
        }'
}
