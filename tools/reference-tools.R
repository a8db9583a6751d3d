# What tools/classic-references.R and tools/3d-references.R share: their
# command line (--only=a,b and --out=DIR), what they need to run (rgl under
# xvfb-run) and the rendering of one picture. Sourced from the top of the
# checkout.

args <- commandArgs(trailingOnly = TRUE)
arg_value <- function(name, default = NULL) {
  hit <- grep(sprintf("^--%s=", name), args, value = TRUE)
  if (length(hit) == 0) default else sub(sprintf("^--%s=", name), "", hit[length(hit)])
}
only <- arg_value("only")
only <- if (is.null(only)) NULL else strsplit(only, ",")[[1]]

require_reference_tools <- function() {
  if (!nzchar(Sys.which("xvfb-run"))) stop("xvfb-run is needed (Debian: xvfb)")
  if (!nzchar(system.file(package = "rgl"))) stop("rgl is not installed")
}

# One rendering process under xvfb-run, running the lines `driver_code(png)`;
# TRUE when it wrote a 256 x 256 PNG.
render_once <- function(driver_code, png_file) {
  driver <- tempfile(fileext = ".R")
  writeLines(driver_code(normalizePath(png_file, mustWork = FALSE)), driver)
  unlink(png_file)
  output <- suppressWarnings(system2(
    "xvfb-run", c("-a", "-s", shQuote("-screen 0 1024x768x24"),
                  file.path(R.home("bin"), "Rscript"), "--vanilla", shQuote(driver)),
    stdout = TRUE, stderr = TRUE, timeout = 300))
  ok <- file.exists(png_file) && any(grepl("^rendered 256 x 256", output))
  if (!ok) cat(paste0("    ", utils::tail(output, 15)), sep = "\n")
  ok
}

# Renders twice in separate processes and keeps the picture only when both agree pixel
# for pixel, so that a reference never records a transient state of the window.
render <- function(label, driver_code, png_file) {
  started <- Sys.time()
  second <- tempfile(fileext = ".png")
  ok <- FALSE
  for (attempt in 1:3) {
    if (!render_once(driver_code, png_file) || !render_once(driver_code, second)) break
    ok <- identical(png::readPNG(png_file), png::readPNG(second))
    if (ok) break
    cat(sprintf("    %s: two renderings differ, again\n", label))
  }
  if (!ok) unlink(png_file)
  cat(sprintf("%-32s %-6s %5.1f s  %s\n", label, if (ok) "ok" else "FAILED",
              as.numeric(Sys.time() - started, units = "secs"),
              if (ok) png_file else ""))
  ok
}

# The lines that end a driver: the PNG's size, which render_once() checks.
size_report_code <- function(png_file) {
  c(sprintf("size <- dim(png::readPNG(%s))[1:2]", deparse(png_file)),
    "if (!identical(size, c(256L, 256L))) stop('the snapshot is ', size[2], ' x ', size[1])",
    "cat('rendered', size[2], 'x', size[1], '\\n')")
}

# Renders each of `scripts` (named paths, those in `only` if given) into
# out_dir/<name>.png with `driver_code(script, png)`; TRUE per success.
render_scripts <- function(scripts, driver_code, out_dir) {
  results <- c()
  for (name in names(scripts)) {
    if (!is.null(only) && !name %in% only) next
    results[name] <- render(name, function(png) driver_code(scripts[[name]], png),
                            file.path(out_dir, paste0(name, ".png")))
  }
  results
}

# rgl's code for one picture: the script run on a fresh open3d() device of
# 256 x 256 pixels, then its snapshot (tools/3d-references.R,
# tools/lighting-references.R).
open3d_driver_code <- function(script, png_file) {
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
