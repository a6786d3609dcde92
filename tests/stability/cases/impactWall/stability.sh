# Violent impact: the dam-break front (damBreak2D, l0 = a/20, adjustable step, maxCo 0.2) hits the far
# wall at about 0.27 s, runs up it and falls back; run well past the impact.
geometry=damBreak2D
expect=completes
# The run-up on the far wall goes higher than its top (3a = 1.5 H): a splash may flow out over it.
maxOutflow=0.1
criterion="runs to endTime, bounded (at most 10 % of the water splashed out over the far wall); the front reaches the far wall (largest Z >= 3.9) and never passes its wall layer (Z <= 4 + l0/a)"
shortVersion() { setEntry system/controlDict endTime 0.4; }
fullVersion() { setEntry system/controlDict endTime 2; }
metric() {
    local range lowest highest
    range=$(frontRange) || { echo "$range"; return 1; }
    read -r lowest highest <<< "$range"
    echo "front Z in [$lowest, $highest]"
    isTrue "$highest >= 3.9 && $highest <= 4 + $(caseSpacing) / 0.146"
}
