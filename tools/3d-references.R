# Renders the reference pictures of the *3d scripts (tests/testthat/threed/) with the real
# rgl (1.0.1, the Debian package r-cran-rgl) for tests/testthat/test-3d-pictures.R.
#
# Usage, from the top of the checkout:
#   Rscript tools/3d-references.R [--only=points,view3d] [--out=DIR]
#
# Each script runs in a fresh Rscript process under xvfb-run, after open3d() on a 256 x 256
# rgl window; its snapshot goes to DIR/<name>.png (DIR: tests/testthat/ref/3d). Each is
# rendered twice and kept only when both agree pixel for pixel. rgl and rglvtk never share
# a process: this tool loads only rgl, the test suite only rglvtk.

source(file.path("tools", "reference-tools.R"))
out_dir <- arg_value("out", file.path("tests", "testthat", "ref", "3d"))
script_dir <- file.path("tests", "testthat", "threed")
scripts <- sort(list.files(script_dir, pattern = "\\.R$", full.names = TRUE))
names(scripts) <- sub("\\.R$", "", basename(scripts))

require_reference_tools()
dir.create(out_dir, recursive = TRUE, showWarnings = FALSE)


results <- render_scripts(scripts, open3d_driver_code, out_dir)
cat(sprintf("%d rendered, %d failed\n", sum(results), sum(!results)))
quit(status = if (all(results)) 0 else 1)
