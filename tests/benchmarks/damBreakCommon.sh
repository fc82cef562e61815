# shellcheck shell=bash
# Shared by damBreakVsInterFoam.sh (benchmark) and the validation tests
# damBreakAgainstInterFoam.sh, damBreakExportedToInterFoam.sh and damBreakRotated.sh: the
# OpenFOAM v1912 peer (DESIGN.md, "Peers on this machine"), its damBreak tutorial meshed by
# its own blockMesh, and the Keelson case on that very polyMesh.
# Source it from a bash script running with set -euo pipefail.

BENCH_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
DAMBREAK_TOOL="$BENCH_DIR/dambreak/dambreak_tool.py"
# Overridable to check the skip path of the validation test.
FOAM_BASHRC=${KEELSON_FOAM_BASHRC:-/usr/share/openfoam/etc/bashrc}
DAMBREAK_TUTORIAL=/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/laminar/damBreak/damBreak

say() { printf '%s\n' "$*" >&2; }
die() { say "error: $*"; exit 1; }

peer_installed() { [[ -f "$FOAM_BASHRC" && -d "$DAMBREAK_TUTORIAL" ]]; }

# validation_start NEEDS KEELSON_BATCH WORKDIR: the validation scripts' arguments into
# $batch and $work. Exits 77 (CTest's skip) when OpenFOAM is not installed, or with NEEDS
# "tutorial" its damBreak tutorial (openfoam-examples) either; NEEDS "solver" asks for
# OpenFOAM alone.
validation_start() {
    local needs=$1
    shift
    [[ $# -eq 2 ]] || die "usage: $0 KEELSON_BATCH WORKDIR"
    batch=$1
    work=$2
    if [[ ! -f "$FOAM_BASHRC" || ( "$needs" == tutorial && ! -d "$DAMBREAK_TUTORIAL" ) ]]; then
        say "skipped: OpenFOAM v1912 is not installed ($FOAM_BASHRC, $DAMBREAK_TUTORIAL);"
        say "         apt-get install -y openfoam openfoam-examples"
        exit 77
    fi
    [[ -x "$batch" ]] || die "$batch is not an executable keelson-batch"
}

install_peer() {
    if ! peer_installed; then
        say "installing the peer: apt-get install -y openfoam openfoam-examples"
        apt-get install -y openfoam openfoam-examples >&2 ||
            { apt-get update >&2 && apt-get install -y openfoam openfoam-examples >&2; } ||
            die "cannot install openfoam and openfoam-examples"
    fi
    if [[ ! -x /usr/bin/time ]]; then
        say "installing GNU time (peak memory): apt-get install -y time"
        apt-get install -y time >&2 || die "cannot install the time package"
    fi
}

# OpenFOAM's bashrc reads unset variables and prints harmless warnings.
source_foam() {
    set +u
    # shellcheck disable=SC1090
    source "$FOAM_BASHRC" >/dev/null 2>&1 || true
    set -u
    command -v interFoam >/dev/null || die "interFoam not found after sourcing $FOAM_BASHRC"
}

# make_foam_case DIR FACTOR END_TIME WRITE_INTERVAL [DEPTH_CELLS]
# The tutorial with every in-plane block count times FACTOR, meshed by blockMesh and
# initialised by setFields, to run for END_TIME seconds. Its per-step sampleSets (two
# VTK files a step) are left out: Keelson's equivalent monitors cost next to nothing,
# and writing files every step would charge interFoam for I/O rather than for solving.
# DEPTH_CELLS > 1 (default 1) makes the case 3D: that many cells through the tank's depth
# (0.0146 m), and the front and back (defaultFaces) become walls (noSlip, fixedFluxPressure,
# zeroGradient alpha) instead of empty.
make_foam_case() {
    local dir=$1 factor=$2 end=$3 write=$4 depth=${5:-1}
    rm -rf "$dir"
    mkdir -p "$(dirname "$dir")"
    cp -r "$DAMBREAK_TUTORIAL" "$dir"
    chmod -R u+w "$dir"
    find "$dir" -name '*.gz' -exec gunzip -f {} +
    cp "$dir/0/alpha.water.orig" "$dir/0/alpha.water"
    sed -i '/^#sinclude.*sampling/d' "$dir/system/controlDict"
    if [[ "$factor" != 1 ]]; then
        python3 "$DAMBREAK_TOOL" refine-blocks "$dir/system/blockMeshDict" "$factor" >&2
    fi
    if [[ "$depth" != 1 ]]; then
        python3 "$DAMBREAK_TOOL" deepen-blocks "$dir/system/blockMeshDict" "$depth" >&2
        foamDictionary -entry defaultPatch -set "{ name defaultFaces; type wall; }" \
            "$dir/system/blockMeshDict" >/dev/null
        foamDictionary -entry boundaryField.defaultFaces -set "{ type noSlip; }" \
            "$dir/0/U" >/dev/null
        foamDictionary -entry boundaryField.defaultFaces \
            -set "{ type fixedFluxPressure; value uniform 0; }" "$dir/0/p_rgh" >/dev/null
        local alpha
        for alpha in "$dir/0/alpha.water" "$dir/0/alpha.water.orig"; do
            foamDictionary -entry boundaryField.defaultFaces -set "{ type zeroGradient; }" \
                "$alpha" >/dev/null
        done
    fi
    foamDictionary -entry endTime -set "$end" "$dir/system/controlDict" >/dev/null
    foamDictionary -entry writeInterval -set "$write" "$dir/system/controlDict" >/dev/null
    (cd "$dir" && blockMesh >log.blockMesh 2>&1) || die "blockMesh failed: $dir/log.blockMesh"
    (cd "$dir" && setFields >log.setFields 2>&1) || die "setFields failed: $dir/log.setFields"
    say "OpenFOAM case $dir: $(grep -m1 -o 'nCells: [0-9]*' "$dir/log.blockMesh" || true)"
}

# decompose_foam_case DIR RANKS: splits the case into RANKS pieces along x (method
# simple) for a parallel run, writing system/decomposeParDict.
decompose_foam_case() {
    local dir=$1 ranks=$2
    cat >"$dir/system/decomposeParDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $ranks;
method simple;
coeffs { n ($ranks 1 1); }
EOF
    rm -rf "$dir"/processor*
    (cd "$dir" && decomposePar >log.decomposePar 2>&1) ||
        die "decomposePar failed: $dir/log.decomposePar"
}

# timed NAME DIR COMMAND...: runs COMMAND in DIR under /usr/bin/time -v; its output goes to
# DIR/log.NAME, the time report to DIR/time.NAME. The machine load before and after goes
# to stderr and, when LOAD_LOG names a file, into it.
timed() {
    local name=$1 dir=$2 line
    shift 2
    line="$(date +%T) $name starts: load average $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
    say "$line"
    [[ -n "${LOAD_LOG:-}" ]] && echo "$line" >>"$LOAD_LOG"
    (cd "$dir" && /usr/bin/time -v -o "time.$name" "$@" >"log.$name" 2>&1) ||
        die "$name failed, see $dir/log.$name"
    line="$(date +%T) $name ends:   load average $(cut -d' ' -f1-3 /proc/loadavg)"
    say "$line"
    [[ -n "${LOAD_LOG:-}" ]] && echo "$line" >>"$LOAD_LOG"
    return 0
}

find_keelson_batch() {
    local candidate=${KEELSON_BATCH:-}
    [[ -z "$candidate" ]] && candidate=$(command -v keelson-batch || true)
    [[ -n "$candidate" && -x "$candidate" ]] ||
        die "keelson-batch not found: set KEELSON_BATCH=/path/to/build/app/keelson-batch"
    printf '%s\n' "$candidate"
}
