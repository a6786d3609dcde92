# Hydrostatic pressure error of one time folder of hydrostatic2D, from its ASCII field files:
#   awk -v H=0.3 -v l0=0.01 [-v rho=1000 -v g=9.81] -f hydrostaticError.awk TIME/kind TIME/positions TIME/p
# prints "bottomError noise" where
#   bottomError = sum p / sum rho g (H - y) - 1 over the bottom fluid row (y < l0), and
#   noise       = rms of p - rho g (H - y) over the fluid below H - 3 l0, divided by rho g H
# (the measures of tests/validation/HydrostaticTest.cpp). An ASCII field file is a FoamFile header, the
# count, "(", one value per line ("(x y z)" for vectors), ")".
BEGIN {
    if (rho == "") rho = 1000
    if (g == "") g = 9.81
    if (H == "" || l0 == "") { print "hydrostaticError.awk: set -v H=... -v l0=..." > "/dev/stderr"; exit 2 }
}
FNR == 1 { file++; inList = 0; previous = "" }
!inList && $1 == "(" && previous ~ /^[0-9]+$/ { inList = 1; n = 0; next }
inList && $1 == ")" { inList = 0; count[file] = n; next }
inList {
    if (file == 1) kind[n] = $1
    else if (file == 2) { gsub(/[()]/, ""); y[n] = $2 }
    else p[n] = $1
    n++
    next
}
{ previous = $1 }
END {
    if (count[1] == 0 || count[1] != count[2] || count[1] != count[3]) {
        print "hydrostaticError.awk: the kind, positions and p files do not hold the same number of values" \
            > "/dev/stderr"
        exit 2
    }
    for (i = 0; i < count[1]; i++) {
        if (kind[i] != 0) continue  # fluid only
        expected = rho * g * (H - y[i])
        if (y[i] < l0) { bottomSum += p[i]; expectedSum += expected }
        if (y[i] < H - 3 * l0) { noise += (p[i] - expected) ^ 2; interior++ }
    }
    if (expectedSum == 0 || interior == 0) {
        print "hydrostaticError.awk: no fluid particle near the bottom" > "/dev/stderr"
        exit 2
    }
    printf "%.6g %.6g\n", bottomSum / expectedSum - 1, sqrt(noise / interior) / (rho * g * H)
}
