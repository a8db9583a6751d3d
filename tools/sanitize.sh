#!/bin/sh
# Runs the test suite once with rglvtk built under AddressSanitizer and
# UndefinedBehaviorSanitizer (R itself and VTK are not instrumented).
#   sh tools/sanitize.sh [LIBRARY [FILTER]]   # from anywhere in the checkout
# FILTER, a regular expression, runs only the matching test files (testthat's
# filter); with a LIBRARY that already holds the instrumented build,
# RGLVTK_SANITIZE_REUSE=1 skips the build. RGLVTK_SANITIZE_SCRIPT=FILE runs
# the R script FILE (a path from the checkout's top, or absolute; its
# arguments in RGLVTK_SANITIZE_ARGS) instead of the tests, e.g. the fuzzer:
#   RGLVTK_SANITIZE_SCRIPT=tools/fuzz-readers.R sh tools/sanitize.sh /tmp/asan-lib
# The instrumented package is built from a copy of the checkout (the
# checkout's own object files stay as they are) and installed into LIBRARY,
# a private library: by default a temporary one, removed at the end. It is
# never installed into R's system or site library. ASan's runtime is
# preloaded into R. Leak detection is off: R and Mesa keep memory until exit
# by design.
set -eu
cd "$(dirname "$0")/.."
top=$(pwd)
work=$(mktemp -d)
if [ $# -ge 1 ]; then
  lib=$1
  mkdir -p "$lib"
else
  lib="$work/lib"
  mkdir "$lib"
fi
# RGLVTK_SANITIZE_SRC=DIR keeps the copy (and its instrumented object
# files) in DIR, so that the next build recompiles only what changed.
src="${RGLVTK_SANITIZE_SRC:-$work/src}"
preclean=--preclean
[ -n "${RGLVTK_SANITIZE_SRC:-}" ] && preclean=
mkdir -p "$src"
# The sources without build products (git ls-files would miss uncommitted files).
tar -C "$top" --exclude=.git --exclude='*.o' --exclude='*.so' --exclude='*.Rcheck' -cf - . |
  tar -C "$src" -xf -
cat > "$work/Makevars" <<MK
CXX17FLAGS = -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize=vptr
SHLIB_CXX17LDFLAGS = -shared -fsanitize=address,undefined
MK
if [ "${RGLVTK_SANITIZE_REUSE:-0}" != 1 ]; then
  RGLVTK_KEEP_DEBUG=1 R_MAKEVARS_USER="$work/Makevars" R CMD INSTALL $preclean --no-test-load -l "$lib" "$src"
fi
filter=${2:-}
log="$work/logs"
mkdir "$log"
export LD_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
export ASAN_OPTIONS="detect_leaks=0:halt_on_error=0:log_path=$log/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=0:log_path=$log/ubsan"
export R_LIBS="$lib${R_LIBS:+:$R_LIBS}"
if [ -n "${RGLVTK_SANITIZE_SCRIPT:-}" ]; then
  # Word splitting of the arguments is meant.
  # shellcheck disable=SC2086
  Rscript "$RGLVTK_SANITIZE_SCRIPT" ${RGLVTK_SANITIZE_ARGS:-} || true
else
  RGLVTK_SANITIZE_FILTER="$filter" Rscript -e 'f <- Sys.getenv("RGLVTK_SANITIZE_FILTER"); testthat::test_dir("tests/testthat", filter = if (nzchar(f)) f, package = "rglvtk", load_package = "installed", stop_on_failure = FALSE)' || true
fi
unset LD_PRELOAD
if ls "$log"/* > /dev/null 2>&1; then
  keep=$(mktemp -d)
  cp "$log"/* "$keep"/
  echo "sanitizer reports in $keep:"
  grep -h -A3 "ERROR: AddressSanitizer\|runtime error" "$keep"/* | head -50
else
  echo "no sanitizer reports"
fi
if [ $# -ge 1 ]; then
  echo "the instrumented rglvtk stays in $lib"
fi
rm -rf "$work"
