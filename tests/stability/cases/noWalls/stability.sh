# Degenerate: fluid with no walls (a 10 x 10 block). noWalls/floating: g = 0, the block floats at rest and
# must stay so. noWalls/falling: g = 9.81 m/s^2, it falls out of the domain (the particles' bounding box
# grown by its size): every particle must flow out (become an outflow particle, at rest where it left),
# none lost, and the run go on to endTime.
case $parameter in
    floating) expect=completes criterion="runs to endTime, bounded; fluid drift max < 0.5 l0" ;;
    falling) expect=completes maxOutflow=1 criterion="runs to endTime; every fluid particle flowed out of the domain, below the block, and the log says so" ;;
    *) echo "noWalls: the parameter is floating or falling, not '$parameter'" >&2; exit 2 ;;
esac
noWallsVersion() {
    [ "$parameter" = falling ] || setEntry constant/g value "(0 0 0)"
    setEntry system/controlDict endTime "$1"
}
shortVersion() { noWallsVersion 0.5; }
fullVersion() { noWallsVersion 5; }
metric() {
    local meanDrift maxDrift fluid gone below logged
    if [ "$parameter" = falling ]; then
        fluid=$(particleTable 0 | awk '$9 == 0' | wc -l)
        gone=$(particleTable "$time" | awk '$9 == 3' | wc -l)
        below=$(particleTable "$time" | awk -v D="$(caseDimension)" '$9 == 3 && $(D + 1) < 0' | wc -l)
        logged=$(grep -c '^Outflow: ' log.mpsFoamGPU)
        echo "$gone of $fluid fluid particles flowed out, $below of them below the block they fell from; $logged Outflow lines in the log"
        [ "$gone" -eq "$fluid" ] && [ "$below" -eq "$fluid" ] && [ "$logged" -gt 0 ]
        return
    fi
    read -r meanDrift maxDrift < <(drift "$time")
    echo "drift mean $meanDrift l0, max $maxDrift l0"
    isTrue "$maxDrift < 0.5"
}
