# Degenerate: fluid with no walls (a 10 x 10 block). noWalls/floating: g = 0, the block floats at rest and
# must stay so. noWalls/falling: g = 9.81 m/s^2, it falls out of the domain (the particles' bounding box
# grown by its size): the solver must stop it with "left the domain".
case $parameter in
    floating) expect=completes criterion="runs to endTime, bounded; fluid drift max < 0.5 l0" ;;
    falling) expect=diagnoses expectCause="left the domain" criterion="the solver stops the run: fluid particle ... left the domain" ;;
    *) echo "noWalls: the parameter is floating or falling, not '$parameter'" >&2; exit 2 ;;
esac
noWallsVersion() {
    [ "$parameter" = falling ] || setEntry constant/g value "(0 0 0)"
    setEntry system/controlDict endTime "$1"
}
shortVersion() { noWallsVersion 0.5; }
fullVersion() { noWallsVersion 5; }
metric() {
    local meanDrift maxDrift
    read -r meanDrift maxDrift < <(drift "$time")
    echo "drift mean $meanDrift l0, max $maxDrift l0"
    [ "$parameter" = falling ] || isTrue "$maxDrift < 0.5"
}
