# Violent impact on an obstacle: the dam break (l0 = a/20) with a box on the floor in the front's path
# (x in [2a, 2a + 4 l0], 8 l0 high): the jet over the box, the impact on the far wall, run past both.
geometry=damBreak2D
expect=completes
# The run-up on the far wall goes higher than its top (3a = 1.5 H): a splash may flow out over it.
maxOutflow=0.1
criterion="runs to endTime, bounded (at most 10 % of the water splashed out over the far wall); at every written time no fluid particle centre inside the box (its wall layer excluded)"
shortVersion() { setEntry system/controlDict endTime 0.4; }
fullVersion() { setEntry system/controlDict endTime 2; }
metric() {
    local t inside worst=0 at=""
    for t in $(ls -d [0-9]* | sort -g); do
        # the box [0.292, 0.3212] x [0, 0.0584]; its wall layer's centres lie l0/2 inside the surface
        inside=$(particleTable "$t" | awk -v h="$(caseSpacing)" '$9 == 0 && $2 > 0.292 + h && $2 < 0.3212 - h && $3 < 0.0584 - h { n++ } END { print n + 0 }')
        [ "$inside" -gt "$worst" ] && worst=$inside at=$t
    done
    if [ "$worst" -gt 0 ]; then echo "$worst fluid particles inside the obstacle at $at"; return 1; fi
    echo "no fluid inside the obstacle at any of $(ls -d [0-9]* | wc -l) written times"
}
