# What accuracy costs in time: every quality knob of rglvtk at every setting,
# on a fixed scene, timed (median of several snapshots in this one process)
# and compared with a reference picture.
#
#   Rscript inst/bench/accuracy.R [output-directory]
#
# Writes ACCURACY.md (a markdown table) and accuracy.png (error against time,
# one curve per knob) into the output directory (default: inst/bench).
library(rglvtk)
options(rglvtk.display = "private")
args <- commandArgs(trailingOnly = TRUE)
out_dir <- if (length(args)) args[1] else file.path("inst", "bench")
dir.create(out_dir, showWarnings = FALSE, recursive = TRUE)
size <- 400
runs <- 5

# A snapshot of an unchanged offscreen scene reuses the frame already
# rendered; each timed snapshot here renders it again first (internal hook),
# except supersampled ones, which always render their large frame.
snapshot <- function() {
  f <- tempfile(fileext = ".png")
  if (rgl.quality()$antialias != "ssaa") rglvtk:::rglvtk_render_now()
  rgl.snapshot(f)
  img <- png::readPNG(f) * 255
  attr(img, "bytes") <- file.size(f)
  unlink(f)
  img
}

# Median wall time of a snapshot (render, read back, PNG), and the picture.
measure <- function() {
  img <- snapshot()  # warm-up: shaders compiled, buffers uploaded
  times <- replicate(runs, system.time(snapshot())[["elapsed"]])
  list(img = img, seconds = stats::median(times), bytes = attr(img, "bytes"))
}

compare <- function(img, ref) {
  d <- abs(img - ref)
  worst <- apply(d, c(1, 2), max)
  c(mean = mean(d), max = max(d), wrong = mean(worst > 8))
}

rows <- list()
record <- function(knob, setting, m, ref) {
  e <- if (is.null(ref)) c(mean = 0, max = 0, wrong = 0) else compare(m$img, ref)
  rows[[length(rows) + 1]] <<- data.frame(knob = knob, setting = setting,
                                          ms = 1000 * m$seconds, mean_err = e[["mean"]],
                                          max_err = e[["max"]], wrong = e[["wrong"]],
                                          kb = m$bytes / 1024)
}

# --- 1. transparency: interleaved translucent sheets -------------------------
translucent_scene <- function() {
  rgl.clear()
  x <- seq(-1, 1, length.out = 30)
  colours <- c("red", "green", "blue", "yellow")
  for (k in 1:4) {
    y <- outer(x, x, function(a, b) 0.4 * sin(3 * a + k) * cos(2 * b - k))
    rgl.surface(x, x, y + (k - 2.5) * 0.08, color = colours[k], alpha = 0.45)
  }
}
rgl.open(size, size, offscreen = TRUE)
rgl.viewpoint(theta = 20, phi = 30)
translucent_scene()
rgl.quality("default", peels = 100)
ref <- measure()$img
settings <- list(list("fifo", list(transparency = "fifo")))
for (p in c(1, 2, 4, 8, 16, 100)) {
  settings[[length(settings) + 1]] <- list(sprintf("peel %d", p), list(transparency = "peel",
                                                                       peels = p))
}
for (s in settings) {
  do.call(rgl.quality, c(list("default"), s[[2]]))
  record("transparency", s[[1]], measure(), ref)
}
rgl.close()

# --- 2. anti-aliasing and 3. spheres: against the analytic image -------------
# Unlit white spheres seen orthographically are discs: each pixel's exact
# coverage, sampled 8 x 8 per pixel, is the reference.
set.seed(1)
n <- 40
cx <- runif(n, -3, 3)
cy <- runif(n, -3, 3)
r <- runif(n, 0.15, 0.5)
sphere_scene <- function() {
  rgl.clear()
  rgl.spheres(cx, cy, rep(0, n), radius = r, color = "white", lit = FALSE)
  rgl.points(c(-4, 4), c(-4, 4), c(0, 0), color = "black", lit = FALSE)  # fixes the frame
}
rgl.open(size, size, offscreen = TRUE)
rgl.viewpoint(phi = 0, fov = 0)
sphere_scene()
cam <- rgl.scene()$camera
half <- cam$scale  # half the window height in data units
analytic <- local({
  k <- 8
  sub <- (seq_len(size * k) - 0.5) / (size * k)
  xs <- cam$focal[1] + (sub * 2 - 1) * half
  ys <- cam$focal[2] + (1 - sub * 2) * half  # image rows run downwards
  cover <- matrix(FALSE, size * k, size * k)
  for (i in seq_len(n)) {
    cover <- cover | outer((ys - cy[i])^2, (xs - cx[i])^2, "+") <= r[i]^2
  }
  block <- function(m) {
    v <- rowsum(m * 1, rep(seq_len(size), each = k))
    t(rowsum(t(v), rep(seq_len(size), each = k))) / (k * k)
  }
  a <- block(cover) * 255
  array(a, c(size, size, 3))
})
for (aa in list(list("none", list(antialias = "none")), list("fxaa", list(antialias = "fxaa")),
                list("ssaa 2x", list(antialias = "ssaa", ssaa = 2)),
                list("ssaa 3x", list(antialias = "ssaa", ssaa = 3)),
                list("ssaa 4x", list(antialias = "ssaa", ssaa = 4)))) {
  do.call(rgl.quality, c(list("default"), aa[[2]]))
  record("antialias", aa[[1]], measure(), analytic)
}
for (sp in list(list("imposter", list(spheres = "imposter")),
                list("mesh 8", list(spheres = "mesh", segments = 8)),
                list("mesh 16", list(spheres = "mesh", segments = 16)),
                list("mesh 32", list(spheres = "mesh", segments = 32)),
                list("mesh 64", list(spheres = "mesh", segments = 64)))) {
  do.call(rgl.quality, c(list("default", antialias = "ssaa", ssaa = 4), sp[[2]]))
  record("spheres (4x ssaa)", sp[[1]], measure(), analytic)
}
rgl.close()

# --- 5. lighting: per vertex (RGL's, the default) against per pixel ----------
# A lit surface of 60 x 60 nodes with a highlight. The reference is the default
# (RGL's per-vertex lighting, SPEC 5): the error of "pixel" is how far it
# moves from rgl's picture, its time what the per-pixel shader costs.
rgl.open(size, size, offscreen = TRUE)
rgl.viewpoint(theta = 30, phi = 35)
local({
  x <- seq(-1, 1, length.out = 60)
  rgl.surface(x, x, outer(x, x, function(a, b) 0.5 * exp(-3 * (a^2 + b^2))),
              color = "orange", specular = "white", shininess = 30)
})
rgl.quality("default")
vertex <- measure()
record("lighting", "vertex (default)", vertex, vertex$img)
rgl.quality("default", lighting = "pixel")
record("lighting", "pixel", measure(), vertex$img)
rgl.close()

# --- 4. PNG compression: lossless, time against size -------------------------
rgl.open(size, size, offscreen = TRUE)
translucent_scene()
for (level in c(0, 1, 3, 6, 9)) {
  rgl.quality("default", png = level)
  record("png level", as.character(level), measure(), NULL)
}
rgl.quit()

table <- do.call(rbind, rows)
md <- c(
  sprintf("# What accuracy costs in time (%s, %s, %d x %d, median of %d snapshots)", format(Sys.Date()),
          paste(Sys.info()[c("sysname", "machine")], collapse = " "), size, size, runs),
  "",
  "Errors are against the best setting (transparency: 100 peels), the analytic image",
  "(spheres: exact disc coverage) or RGL's lighting (lighting: per vertex, the default);",
  "wrong = share of pixels off by more than 8 of 255.",
  "",
  "| knob | setting | ms per snapshot | mean error | max error | wrong pixels | PNG KB |",
  "|---|---|---:|---:|---:|---:|---:|",
  sprintf("| %s | %s | %.1f | %.2f | %.0f | %.2f%% | %.0f |", table$knob, table$setting, table$ms,
          table$mean_err, table$max_err, 100 * table$wrong, table$kb))
writeLines(md, file.path(out_dir, "ACCURACY.md"))
cat(md, sep = "\n")

grDevices::png(file.path(out_dir, "accuracy.png"), width = 720, height = 480,
               type = if (capabilities("cairo")) "cairo" else "Xlib")
knobs <- unique(table$knob[table$knob != "png level"])
cols <- c("firebrick", "steelblue", "darkgreen", "darkorange")
plot(NA, xlim = range(table$ms), ylim = c(0, max(table$mean_err) * 1.1),
     xlab = "milliseconds per snapshot (render + read back + PNG)",
     ylab = "mean absolute pixel error (0-255)", log = "x",
     main = "rglvtk: accuracy against time, one curve per knob")
for (i in seq_along(knobs)) {
  t <- table[table$knob == knobs[i], ]
  t <- t[order(t$ms), ]
  lines(t$ms, t$mean_err, col = cols[i], lwd = 2, type = "b", pch = 19)
  text(t$ms, t$mean_err, t$setting, pos = 3, cex = 0.7, col = cols[i])
}
legend("topright", legend = knobs, col = cols, lwd = 2, bty = "n")
invisible(grDevices::dev.off())
cat("wrote", file.path(out_dir, "ACCURACY.md"), "and accuracy.png\n")
