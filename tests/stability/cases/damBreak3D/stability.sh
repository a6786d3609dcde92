# A small 3D case: a dam break in a narrow tank (see system/blockParticlesDict), past the impact on the
# far wall (the front gets there at about 0.2 s).
expect=completes
# The run-up on the far wall goes higher than its top (3a = 1.5 H): a splash may flow out over it.
maxOutflow=0.1
criterion="runs to endTime, bounded (at most 10 % of the water splashed out over the far wall); front 1 <= Z <= 4 + l0/a at every written time"
threeDVersion() {
    setEntry constant/g value "(0 0 -9.81)"
    setEntry system/blockParticlesDict spacing "$1"
    setEntry system/controlDict endTime "$2"
}
shortVersion() { threeDVersion 0.02 0.3; }
fullVersion() { threeDVersion 0.01 0.8; }
metric() {
    local range lowest highest
    range=$(frontRange) || { echo "$range"; return 1; }
    read -r lowest highest <<< "$range"
    echo "$(particleTable 0 | awk '$9 == 0' | wc -l) fluid particles, front Z in [$lowest, $highest]"
    isTrue "$lowest >= 1 && $highest <= 4 + $(caseSpacing) / 0.08"
}
