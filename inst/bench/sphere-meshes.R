# What spheres drawn as meshes cost in memory, against the estimate that
# refuses requests the memory cannot hold (SphereSet::meshBytes, issue 22).
#
#   Rscript inst/bench/sphere-meshes.R
#
# Each case runs in a fresh R process: a 64 x 64 offscreen device with
# rgl.quality(spheres = "mesh", segments = s); the peak resident memory
# (VmHWM) of adding n spheres and rendering them once, above the process's
# VmRSS with the device open and a snapshot taken. Columns: n, segments,
# lit, per-sphere colours, texture, estimate and measured (MB), their ratio,
# the seconds taken.
options(warn = 1)
child <- commandArgs(TRUE)
if (length(child) == 6L && child[1] == "--child") {
  library(rglvtk)
  n <- as.numeric(child[2]); segments <- as.integer(child[3])
  lit <- as.logical(child[4]); col <- as.logical(child[5]); tex <- as.logical(child[6])
  mb <- function(key) {
    s <- grep(paste0("^", key, ":"), readLines("/proc/self/status"), value = TRUE)
    as.numeric(gsub("[^0-9]", "", s)) / 1024
  }
  rgl.open(64, 64, offscreen = TRUE)
  rgl.quality(spheres = "mesh", segments = segments)
  texture <- if (tex) {
    t <- tempfile(fileext = ".png"); png::writePNG(array(0.5, c(8, 8, 3)), t); t
  }
  f <- tempfile(fileext = ".png")
  rgl.snapshot(f); invisible(gc()); base <- mb("VmRSS")
  writeLines("5", "/proc/self/clear_refs")  # resets VmHWM
  x <- runif(n)
  took <- system.time({
    rgl.spheres(x, x, x, radius = 0.01, lit = lit, texture = texture,
                color = if (col) rainbow(n) else "red")
    rgl.snapshot(f)
  })[["elapsed"]]
  measured <- mb("VmHWM") - base
  estimate <- rglvtk:::rglvtk_test_sphere_mesh_bytes(n, segments, lit, tex, col) / 2^20
  cat(sprintf("%8g %8d %5s %5s %5s %9.0f %9.0f %6.2f %6.1f\n", n, segments, lit, col, tex,
              estimate, measured, estimate / measured, took))
  quit(save = "no")
}
cases <- list(
  list(n = 2e5, segments = 8, lit = TRUE, col = FALSE, tex = FALSE),
  list(n = 2e4, segments = 32, lit = TRUE, col = FALSE, tex = FALSE),
  list(n = 2e4, segments = 32, lit = FALSE, col = FALSE, tex = FALSE),
  list(n = 2e4, segments = 32, lit = TRUE, col = TRUE, tex = FALSE),
  list(n = 2e4, segments = 32, lit = TRUE, col = FALSE, tex = TRUE),
  list(n = 1000, segments = 128, lit = TRUE, col = FALSE, tex = FALSE),
  list(n = 2000, segments = 128, lit = FALSE, col = FALSE, tex = FALSE))
cat(sprintf("%8s %8s %5s %5s %5s %9s %9s %6s %6s\n", "n", "segments", "lit", "col", "tex",
            "est MB", "meas MB", "ratio", "secs"))
script <- sub("^--file=", "", grep("^--file=", commandArgs(FALSE), value = TRUE)[1])
for (k in cases) {
  system2(file.path(R.home("bin"), "Rscript"),
          c("--vanilla", shQuote(script), "--child", format(k$n), k$segments, k$lit, k$col, k$tex))
}
