# Renders the reference pictures of tests/testthat/test-lighting.R's comparisons with
# rgl's own lighting (SPEC 5): each scene of `lighting_scenes` below, drawn by the real rgl
# (1.0.1) on a 256 x 256 window under xvfb-run, into tests/testthat/ref/lighting/<name>.png.
#
# Usage, from the top of the checkout:
#   Rscript tools/lighting-references.R [--only=quad,surface-front] [--out=DIR]
#
# The scenes are the code test-lighting.R runs under rglvtk (lighting_scene_code()), so
# both draw the same thing. rgl and rglvtk never share a process.

source(file.path("tools", "reference-tools.R"))
source(file.path("tests", "testthat", "helper-lighting-scenes.R"))
out_dir <- arg_value("out", file.path("tests", "testthat", "ref", "lighting"))
require_reference_tools()
dir.create(out_dir, recursive = TRUE, showWarnings = FALSE)

scripts <- vapply(names(lighting_scenes), function(name) {
  file <- file.path(tempdir(), paste0(name, ".R"))
  writeLines(lighting_scene_code(name), file)
  file
}, character(1))


results <- render_scripts(scripts, open3d_driver_code, out_dir)
cat(sprintf("%d rendered, %d failed\n", sum(results), sum(!results)))
quit(status = if (all(results)) 0 else 1)
