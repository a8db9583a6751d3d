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

driver_code <- function(script, png_file) {
  c("options(rgl.useNULL = FALSE, warn = 1)",
    "suppressPackageStartupMessages(library(rgl))",
    "open3d()",
    "par3d(windowRect = c(0, 0, 256, 256))",
    # The window manager may take a moment to resize the window.
    "for (i in 1:50) if (all(par3d('viewport')[3:4] == 256)) break else Sys.sleep(0.1)",
    sprintf("sys.source(%s, envir = new.env(parent = globalenv()), keep.source = FALSE)",
            deparse(normalizePath(script))),
    "stopifnot(all(par3d('viewport')[3:4] == 256))",
    sprintf("rgl.snapshot(%s)", deparse(png_file)),
    size_report_code(png_file))
}

results <- render_scripts(scripts, driver_code, out_dir)
cat(sprintf("%d rendered, %d failed\n", sum(results), sum(!results)))
quit(status = if (all(results)) 0 else 1)
