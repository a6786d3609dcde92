# The time step at and beyond the Courant limit: the dam break (damBreak2D, l0 = a/20) with a fixed step
# dt = Co l0 / sqrt(2 g H0) (H0 = 0.292 m, the speed the front can reach), Co = $parameter (0.5, 1, 2).
# Past the limit the run may go wrong, but never silently: it either stays bounded with a sane front or
# the solver stops it with a diagnosis.
geometry=damBreak2D
expect=completesOrDiagnoses
criterion="bounded (garbage checks, front 1 <= Z <= 4 + l0/a (the far wall layer) at every written time) OR a clean diagnosis (exit 1, the solver's message, the last good time on disk and sane)"
courantVersion() {
    setEntry system/controlDict adjustTimeStep no
    setEntry system/controlDict deltaT "$(awk -v Co="$parameter" -v l0="$(caseSpacing)" \
        'BEGIN { printf "%.6g", Co * l0 / sqrt(2 * 9.81 * 0.292) }')"
    setEntry system/controlDict writeControl runTime
    setEntry system/controlDict endTime "$1"
}
shortVersion() { courantVersion 0.3; }
fullVersion() { courantVersion 1.0; }
metric() {
    local range lowest highest
    range=$(frontRange) || { echo "$range"; return 1; }
    read -r lowest highest <<< "$range"
    echo "Co = $parameter (deltaT $(dictValue system/controlDict deltaT) s), front Z in [$lowest, $highest]"
    isTrue "$lowest >= 1 && $highest <= 4 + $(caseSpacing) / 0.146"  # past 4 + l0/a: through the far wall's layer
}
