# nu = 0 on the dam break (damBreak2D, l0 = a/20): the viscosity stage must be left out, and said so in
# the log, and the run must stay bounded without it.
geometry=damBreak2D
expect=completes
# The run-up on the far wall goes higher than its top (3a = 1.5 H): a splash may flow out over it.
maxOutflow=0.1
criterion="runs to endTime, bounded (at most 10 % of the water splashed out over the far wall); the log lists the viscosity stage as left out"
shortVersion() { setEntry constant/transportProperties nu 0; setEntry system/controlDict endTime 0.1; }
fullVersion() { setEntry constant/transportProperties nu 0; setEntry system/controlDict endTime 0.6; }
metric() {
    local line
    line=$(grep -E '^ +left out +viscosity' log.mpsFoamGPU | sed -E 's/^ +//; s/ +/ /g')
    if [ -n "$line" ]; then echo "log: '$line'"; else echo "the log does not say the viscosity stage is left out"; return 1; fi
}
