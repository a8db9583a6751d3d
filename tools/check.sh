#!/bin/sh
# Builds the package tarball and runs R CMD check --as-cran on it, as CRAN
# would: sh tools/check.sh [DIR] (default: a temporary directory, kept).
# R's default PDF manual fonts are times and inconsolata; Debian ships
# inconsolata's LaTeX files only in texlive-fonts-extra (1.4 GB), so the
# manual's code is set in the default monospace font instead (R_RD4PDF =
# "times,hyper"; times comes with texlive-fonts-recommended, which
# tools/install.sh installs). What needs the network
# (CRAN incoming, the clock check) and tools Debian does not install here
# (checkbashisms, qpdf, tidy) are reported by the check itself.
set -eu
cd "$(dirname "$0")/.."
top=$(pwd)
out=${1:-$(mktemp -d)}
mkdir -p "$out"
cd "$out"
R CMD build "$top"
tarball=$(ls -t rglvtk_*.tar.gz | head -n 1)
R_RD4PDF="${R_RD4PDF:-times,hyper}" MAKEFLAGS="${MAKEFLAGS:--j$(nproc 2>/dev/null || echo 2)}" \
  R CMD check --as-cran "$tarball"
echo "check results: $out/rglvtk.Rcheck/00check.log"
