#!/bin/sh
# Runs the test suite once with rglvtk built under AddressSanitizer and
# UndefinedBehaviorSanitizer (R itself and VTK are not instrumented).
#   sh tools/sanitize.sh            # from the checkout's top directory
# The package goes into a private library; ASan's runtime is preloaded into
# R. Leak detection is off: R and Mesa keep memory until exit by design.
set -eu
cd "$(dirname "$0")/.."
lib=$(mktemp -d)
mk=$(mktemp)
cat > "$mk" <<MK
CXX17FLAGS = -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize=vptr
SHLIB_CXX17LDFLAGS = -shared -fsanitize=address,undefined
MK
R_MAKEVARS_USER="$mk" R CMD INSTALL --preclean --no-test-load -l "$lib" .
log=$(mktemp -d)
export LD_PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
export ASAN_OPTIONS="detect_leaks=0:halt_on_error=0:log_path=$log/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=0:log_path=$log/ubsan"
export R_LIBS="$lib"
Rscript -e 'testthat::test_dir("tests/testthat", package = "rglvtk", load_package = "installed", stop_on_failure = FALSE)' || true
unset LD_PRELOAD
R CMD INSTALL --preclean . > /dev/null  # the plain build again, for the other commands
if ls "$log"/* > /dev/null 2>&1; then
  echo "sanitizer reports in $log:"
  grep -h -A3 "ERROR: AddressSanitizer\|runtime error" "$log"/* | head -50
else
  echo "no sanitizer reports"
fi
