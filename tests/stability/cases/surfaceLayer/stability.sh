# Degenerate: a one-row layer of water on the floor, every particle on the free surface (so the pressure
# equation holds only wall particles). Resting water should stay where it is.
expect=completesOrDiagnoses
criterion="a clean diagnosis, OR bounded with the layer at rest: fluid drift max < 1 l0"
shortVersion() { setEntry system/controlDict endTime 0.5; }
fullVersion() { setEntry system/controlDict endTime 5; }
metric() {
    local meanDrift maxDrift
    read -r meanDrift maxDrift < <(drift "$time")
    echo "drift mean $meanDrift l0, max $maxDrift l0"
    [ "$outcome" = diagnosed ] || isTrue "$maxDrift < 1"
}
