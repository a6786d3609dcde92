# Still water held for a long time (tank2D: H = 0.3 m, l0 = 0.01 m, 30 x 30 fluid particles): does the
# pressure stay hydrostatic and the water still?
geometry=tank2D
expect=completes
criterion="runs to endTime; bottom-row pressure within 2 % of rho g (H - y); rms pressure noise below the surface layers < 5 % of rho g H; fluid drift from the start: mean < 0.5 l0, max < 2 l0"
shortVersion() { setEntry system/controlDict endTime 1; setEntry system/controlDict writeInterval 0.5; }
fullVersion() { setEntry system/controlDict endTime 20; setEntry system/controlDict writeInterval 1; }
metric() {
    local bottom noise meanDrift maxDrift
    read -r bottom noise < <(hydrostaticPressure "$time" 0.3)
    read -r meanDrift maxDrift < <(drift "$time")
    echo "bottom p error $bottom %, noise $noise %, drift mean $meanDrift l0, max $maxDrift l0"
    isTrue "$bottom < 2 && $bottom > -2 && $noise < 5 && $meanDrift < 0.5 && $maxDrift < 2"
}
