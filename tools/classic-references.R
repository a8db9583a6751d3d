# Renders the reference pictures of the classic scripts with the real rgl (1.0.1, the
# Debian package r-cran-rgl) for tests/testthat/test-classic.R.
#
# Usage, from the top of the checkout:
#   Rscript tools/classic-references.R [--only=hist3d,bbox] [--out=DIR] [--no-variants]
#
# Each script tests/testthat/classic/<name>.R runs in a fresh Rscript process under
# xvfb-run, on a 256 x 256 rgl window, with the textures of tests/testthat/helper-classic.R;
# its snapshot goes to DIR/<name>.png (DIR: tests/testthat/ref/classic). The calibration
# variants of classic_variants() go to DIR/variants/<variant>.png. rgl and rglvtk never
# share a process: this tool loads only rgl, the test suite only rglvtk.

source(file.path("tools", "reference-tools.R"))
out_dir <- arg_value("out", file.path("tests", "testthat", "ref", "classic"))
with_variants <- !"--no-variants" %in% args

helper <- normalizePath(file.path("tests", "testthat", "helper-classic.R"))
source(helper)
scripts <- classic_scripts(file.path("tests", "testthat", "classic"))
variants <- classic_variants()

require_reference_tools()
dir.create(file.path(out_dir, "variants"), recursive = TRUE, showWarnings = FALSE)

# The R code of one rendering process. `variant` is NULL or a name in classic_variants().
driver_code <- function(script, png_file, variant = NULL) {
  perturb <- if (is.null(variant)) "NULL" else sprintf("classic_variants()[[%s]]$perturb",
                                                        deparse(variant))
  factor <- if (is.null(variant)) 1 else max(1, variants[[variant]]$supersample)
  size <- 256 * factor
  c("options(rgl.useNULL = FALSE, warn = 1)",
    "suppressPackageStartupMessages(library(rgl))",
    sprintf("source(%s)", deparse(helper)),
    "texture_dir <- make_classic_textures(file.path(tempdir(), 'textures'))",
    # rgl 1.0.1 deprecates every rgl.* function; the warnings say nothing here.
    "quiet <- function(expr) withCallingHandlers(expr, warning = function(w) {",
    "  if (grepl('deprecated', conditionMessage(w))) invokeRestart('muffleWarning')",
    "})",
    "quiet({",
    "  rgl.open()",
    sprintf("  par3d(windowRect = c(0, 0, %d, %d))", size, size),
    # The window manager may take a moment to resize the window.
    sprintf("  for (i in 1:50) if (all(par3d('viewport')[3:4] == %d)) break else Sys.sleep(0.1)",
            size),
    # SPEC 3 fixes a black background for a new device, where RGL's started grey
    # (0.3): the references start from the same background, so that they test the rest.
    "  rgl.bg(color = 'black')",
    sprintf("  run_classic_script(%s, texture_dir, %s)", deparse(script), perturb),
    sprintf("  stopifnot(all(par3d('viewport')[3:4] == %d))", size),
    sprintf("  rgl.snapshot(%s)", deparse(png_file)),
    "})",
    if (factor > 1) c(
      sprintf("big <- png::readPNG(%s)", deparse(png_file)),
      sprintf("k <- %d; small <- array(0, c(256, 256, 3))", factor),
      "for (i in 1:k) for (j in 1:k) small <- small + big[seq(i, 256 * k, k), seq(j, 256 * k, k), 1:3] / k^2",
      sprintf("png::writePNG(small, %s)", deparse(png_file))),
    size_report_code(png_file))
}

results <- render_scripts(scripts, driver_code, out_dir)
if (with_variants) {
  for (v in names(variants)) {
    if (!is.null(only) && !variants[[v]]$script %in% only && !v %in% only) next
    results[v] <- render(v, function(png) driver_code(scripts[[variants[[v]]$script]], png, v),
                         file.path(out_dir, "variants", paste0(v, ".png")))
  }
}
cat(sprintf("%d rendered, %d failed\n", sum(results), sum(!results)))
quit(status = if (all(results)) 0 else 1)
