# Computes the rgl.attrib() values test-attrib.R compares with, by running
# rgl 1.0.1 (in its own process; never with rglvtk) on the scene of
# tests/testthat/helper-attrib-scenes.R:
#   Rscript tools/attrib-rgl-values.R  # writes tests/testthat/ref/attrib-rgl.rds
options(rgl.useNULL = TRUE)
suppressPackageStartupMessages(library(rgl))
source(file.path("tests", "testthat", "helper-attrib-scenes.R"))
open3d()
ids <- attrib_scene()
out <- list(values = attrib_values(ids),
            info = rgl.attrib.info(unlist(ids)),
            version = as.character(packageVersion("rgl")))
saveRDS(out, file.path("tests", "testthat", "ref", "attrib-rgl.rds"), version = 2)
