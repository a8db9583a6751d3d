# Renders the pictures of tests/testthat/helper-direct.R's scenes into
# tests/testthat/ref/direct/. Run with the build whose pictures are the
# reference (the one before vtk/DirectMapper):
#   R_LIBS=LIB Rscript tools/direct-references.R
suppressPackageStartupMessages(library(rglvtk))
options(rglvtk.display = "private")
source("tests/testthat/helper-direct.R")
out <- "tests/testthat/ref/direct"
dir.create(out, showWarnings = FALSE, recursive = TRUE)
for (name in names(direct_scenes)) {
  render_direct_scene(name, file.path(out, paste0(name, ".png")))
  cat(name, "\n")
}
