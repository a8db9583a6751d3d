#!/bin/sh
# Installs everything rglvtk needs from Debian's packages, installs the
# package from this checkout and renders the demo picture (demo.png).
# Run as root or with sudo available; packages already present are skipped.
set -eu
cd "$(dirname "$0")/.."

# LaTeX for R Markdown's pdf_document (the document tests): the smallest
# set that renders its default template (texlive-latex-extra for framed.sty,
# which highlighted code needs; lmodern for the fonts); about 340 MB,
# 1.5-4 minutes to install. texlive-fonts-recommended (15 MB): the fonts of
# the PDF manual that R CMD check builds (tools/check.sh).
PACKAGES="r-base-dev r-cran-rcpp r-cran-testthat r-cran-png r-cran-withr
r-cran-magrittr r-cran-knitr r-cran-rmarkdown r-cran-sm r-cran-cli r-cran-magick pandoc imagemagick
libvtk9-dev libglew-dev libfreetype-dev libgl2ps-dev libpng-dev libx11-dev libgl-dev libgl1-mesa-dri libglx-mesa0
xvfb xauth xdotool x11-utils fonts-dejavu-core poppler-utils ghostscript
r-cran-htmlwidgets chromium
texlive-latex-base texlive-latex-recommended texlive-latex-extra lmodern
texlive-fonts-recommended"

missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    missing="$missing $p"
done
if [ -n "$missing" ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  echo "install.sh: installing$missing"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends $missing
fi

# Compile on every core (a serial build of the C++ takes several minutes).
MAKEFLAGS="${MAKEFLAGS:--j$(nproc 2>/dev/null || echo 2)}" R CMD INSTALL --preclean .
Rscript inst/examples/demo.R demo.png
