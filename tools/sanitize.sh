#!/usr/bin/env bash
# Memory-error checks of swgl (see README.md, "Reliability"):
#
#   1. AddressSanitizer over the Rust test crates, if a nightly toolchain is
#      installed (-Zsanitizer is nightly-only; skipped otherwise):
#        RUSTFLAGS=-Zsanitizer=address cargo +nightly test \
#            --target x86_64-unknown-linux-gnu --lib --test NAME...
#      in its own target directory (target/asan), without the test crates
#      that cannot run under ASan (ASAN_EXCLUDE below, with the reason).
#   2. valgrind memcheck over every C program of capi-tests/, built against
#      the release libswgl exactly as tests/capi.rs builds them, run with
#      SWGL_THREADS=1 as `./NAME OUTDIR`:
#        valgrind --error-exitcode=99 --leak-check=full \
#            --errors-for-leak-kinds=definite
#      An error or a definite leak fails the program.
#
# Usage: tools/sanitize.sh [asan|valgrind|all] [NAME...]
#   NAME...  only these capi-tests programs (valgrind part).
# Environment: SWGL_ASAN_RELEASE=1 builds the ASan part in the release
# profile (overflow checks on); SWGL_SANITIZE_OUT (default target/sanitize) for logs and
# builds; SWGL_SANITIZE_GLUT=0 leaves out the GLUT programs (marker
# "capi-test: glut"; headless GLUT in libswgl, run like the others);
# SWGL_SANITIZE_TIMEOUT seconds per program under
# valgrind (default 600).
# Exit status: 0 when every part that ran is clean, 1 otherwise.
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
MODE=${1:-all}
[ $# -gt 0 ] && shift
ONLY=("$@")
OUT=${SWGL_SANITIZE_OUT:-$ROOT/target/sanitize}
TIMEOUT=${SWGL_SANITIZE_TIMEOUT:-600}
mkdir -p "$OUT"
status=0

# Test crates left out of the ASan run, and why.
#   capi:    compiles the C programs of capi-tests/ against the libswgl.so of
#            the same build, which is ASan-instrumented; the C programs are
#            not, and fail to link (undefined reference to `__asan_init' and
#            the other ASan runtime symbols). The valgrind part covers them.
#   dropin, glut_script: compile C programs against that libswgl.so too (the
#            same link failure); their C side is the capi programs' (valgrind).
#   abi:     reads the exported symbols of that libswgl.so with nm: works, but
#            checks nothing about memory; kept (listed here for the record).
ASAN_EXCLUDE=(capi dropin glut_script)

run_asan() {
    if ! rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
        echo "asan: no nightly toolchain (rustup toolchain install nightly): skipped"
        return 0
    fi
    local target=x86_64-unknown-linux-gnu
    local tests=(--lib)
    for f in tests/*.rs; do
        local name
        name=$(basename "$f" .rs)
        local skip=0
        for x in "${ASAN_EXCLUDE[@]}"; do
            [ "$x" = "$name" ] && skip=1
        done
        [ $skip -eq 0 ] && tests+=(--test "$name")
    done
    echo "asan: cargo +nightly test --target $target ${tests[*]} (excluded: ${ASAN_EXCLUDE[*]})"
    local t0=$SECONDS
    # LeakSanitizer (on by default with ASan on Linux) reports unreachable
    # memory at exit as errors too. allocator_may_return_null: an impossible
    # allocation returns NULL as glibc's malloc does (ASan's default aborts),
    # which the library's fallible allocations (try_reserve) turn into
    # GL_OUT_OF_MEMORY, as the tests check.
    # SWGL_ASAN_RELEASE=1: the release profile, with overflow checks kept on
    # (about 3x faster to build and to run than the debug profile).
    local profile=() extra=""
    if [ "${SWGL_ASAN_RELEASE:-0}" = 1 ]; then
        profile=(--release)
        extra="-Coverflow-checks=on"
    fi
    if RUSTFLAGS="-Zsanitizer=address $extra ${RUSTFLAGS:-}" RUSTDOCFLAGS="-Zsanitizer=address" \
        ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:allocator_may_return_null=1:${ASAN_OPTIONS:-}" \
        CARGO_TARGET_DIR="$ROOT/target/asan" \
        cargo +nightly test --no-fail-fast "${profile[@]}" --target "$target" "${tests[@]}" >"$OUT/asan.log" 2>&1; then
        echo "asan: clean ($((SECONDS - t0)) s, log $OUT/asan.log)"
    else
        echo "asan: FAILED ($((SECONDS - t0)) s); first reports from $OUT/asan.log:"
        grep -n -m 20 -A 12 'ERROR: AddressSanitizer\|ERROR: LeakSanitizer\|^test .* FAILED\|panicked at' "$OUT/asan.log" | head -80
        status=1
    fi
}

uses_glut() {
    head -n 3 "$1" | grep -q 'capi-test: glut'
}

run_valgrind() {
    if ! command -v valgrind >/dev/null; then
        echo "valgrind: not installed (apt-get install valgrind): skipped"
        return 0
    fi
    local t0=$SECONDS
    echo "valgrind: cargo build --release (libswgl)"
    if ! cargo build --release --lib >"$OUT/valgrind-build.log" 2>&1; then
        echo "valgrind: the release build failed, see $OUT/valgrind-build.log"
        status=1
        return
    fi
    local lib="$ROOT/target/release"
    local names=()
    if [ ${#ONLY[@]} -gt 0 ]; then
        names=("${ONLY[@]}")
    else
        for f in capi-tests/*.c; do
            names+=("$(basename "$f" .c)")
        done
    fi
    local clean=0 failed=() skipped=()
    for name in "${names[@]}"; do
        local src="$ROOT/capi-tests/$name.c"
        if uses_glut "$src" && [ "${SWGL_SANITIZE_GLUT:-1}" = 0 ]; then
            skipped+=("$name")
            continue
        fi
        local work="$OUT/valgrind/$name"
        rm -rf "$work"
        mkdir -p "$work/out"
        # As tests/capi.rs builds them against swgl.
        if ! cc -O1 "-I$ROOT/include" "$src" -o "$work/$name" "-L$lib" -lswgl "-Wl,-rpath,$lib" -lm \
            >"$work/cc.log" 2>&1; then
            echo "valgrind: $name: compile failed ($work/cc.log)"
            failed+=("$name")
            continue
        fi
        local t1=$SECONDS
        (cd "$work" && SWGL_THREADS=1 LD_LIBRARY_PATH="$lib" timeout "$TIMEOUT" \
            valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
            --log-file="$work/valgrind.log" "./$name" out >"$work/run.log" 2>&1)
        local rc=$?
        if [ $rc -eq 0 ]; then
            clean=$((clean + 1))
            printf 'valgrind: %-28s clean (%d s)\n' "$name" $((SECONDS - t1))
        else
            local why="exit status $rc"
            [ $rc -eq 99 ] && why="valgrind errors"
            [ $rc -eq 124 ] && why="timeout after $TIMEOUT s"
            echo "valgrind: $name: FAILED ($why, $((SECONDS - t1)) s); $work/valgrind.log:"
            head -n 40 "$work/valgrind.log"
            tail -n 5 "$work/run.log"
            failed+=("$name")
        fi
    done
    echo "valgrind: ${clean} clean, ${#failed[@]} failed${failed:+ (${failed[*]})}, ${#skipped[@]} GLUT programs skipped${skipped:+ (${skipped[*]}; SWGL_SANITIZE_GLUT=0)}; $((SECONDS - t0)) s"
    [ ${#failed[@]} -eq 0 ] || status=1
}

case "$MODE" in
    asan) run_asan ;;
    valgrind) run_valgrind ;;
    all) run_asan; run_valgrind ;;
    *) echo "usage: $0 [asan|valgrind|all] [NAME...]" >&2; exit 2 ;;
esac
exit $status
