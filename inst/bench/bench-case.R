# One benchmark case in a fresh R process, for inst/bench/bench.R:
#
#   Rscript bench-case.R IMPL CASE DATADIR OUTDIR
#
# IMPL is rglvtk or rgl; CASE as in rawvtk.cpp, or scale-KIND-N for the
# scaling table (KIND points, surface (N is the grid's side) or spheres; the
# data is made in the process, before the clock starts). Prints
# `phase=seconds` lines.
# The data is read before the clock starts: it stands for the user's vectors.
# rglvtk renders offscreen like the raw-VTK driver; rgl (which has no
# offscreen device) draws in a window on the same X server.

# R's JIT compiles a closure at one of its first calls. For this script's own
# helpers (now(), open_device(), snapshot(), ...) that happened inside the
# timed regions, and the first compile of a process also loads the compiler:
# about 14 ms inside the open case's clock (measured 2026-12-17), a cost of
# the harness and not of the package measured. Both packages' own code is
# byte-compiled when installed; without the JIT only this script's glue, a
# few calls per phase, is interpreted.
invisible(compiler::enableJIT(0))

args <- commandArgs(trailingOnly = TRUE)
stopifnot(length(args) == 4L)
impl <- args[[1]]
case <- args[[2]]
data_dir <- args[[3]]
out_dir <- args[[4]]

read_doubles <- function(name) {
  path <- file.path(data_dir, paste0(name, ".bin"))
  readBin(path, "double", n = file.size(path) / 8)
}
# Microseconds, where proc.time() counts whole milliseconds.
now <- function() as.numeric(Sys.time())
report <- function(...) {
  values <- c(...)
  cat(sprintf("%s=%.6f\n", names(values), values), sep = "")
}
peak_rss <- function() {
  status <- readLines("/proc/self/status")
  as.numeric(sub("[^0-9]*([0-9]+).*", "\\1", grep("^VmHWM:", status, value = TRUE))) * 1024
}
png_file <- function(name) file.path(out_dir, sprintf("%s-%s.png", impl, name))

if (impl == "rglvtk") {
  suppressPackageStartupMessages(library(rglvtk))
  open_device <- function() {
    rgl.open(800, 800, offscreen = TRUE)
    rgl.bg(color = "white")
  }
  render <- function() rglvtk:::rglvtk_render_now()
  turn <- function(theta) {
    rgl.viewpoint(theta = theta, phi = 15)
    render()
  }
  # As a user calls it: the PNG is complete on disk when it returns.
  snapshot <- function(file) rgl.snapshot(file)
  set_view <- function() rgl.viewpoint(theta = 0, phi = 15)
  add_points <- function(x, y, z) rgl.points(x, y, z, color = "blue")
  add_spheres <- function(x, y, z, r, col) rgl.spheres(x, y, z, radius = r, color = col)
  add_surface <- function(x, z, y, alpha) {
    rgl.surface(x, z, y, color = "#339933", alpha = alpha)
  }
  begin_build <- function() invisible()
} else if (impl == "rgl") {
  options(rgl.useNULL = FALSE)
  suppressPackageStartupMessages(library(rgl))
  if (rgl.useNULL()) stop("rgl could not open the X display '", Sys.getenv("DISPLAY"), "'")
  open_device <- function() {
    open3d(windowRect = c(0, 0, 800, 800))
    bg3d(color = "white")
  }
  # rgl draws after every call; skipRedraw holds it so that building and
  # the first render are timed apart.
  begin_build <- function() par3d(skipRedraw = TRUE)
  render <- function() par3d(skipRedraw = FALSE)
  turn <- function(theta) view3d(theta = theta, phi = 15)
  snapshot <- function(file) rgl.snapshot(file, fmt = "png")
  set_view <- function() view3d(theta = 0, phi = 15)
  # rgl's defaults differ (points of size 3); the scene is set to match.
  add_points <- function(x, y, z) points3d(x, y, z, color = "blue", size = 1)
  add_spheres <- function(x, y, z, r, col) spheres3d(x, y, z, radius = r, color = col)
  # rgl.surface, like rglvtk's, takes the heights as y (surface3d as z).
  add_surface <- function(x, z, y, alpha) {
    suppressWarnings(rgl.surface(x, z, y, color = "#339933", alpha = alpha))
  }
} else {
  stop("unknown implementation ", impl)
}

# Build, first render, (optionally) a 1-degree turn and the PNG, each timed;
# `setup` runs on the open device before the clock starts.
timed_phases <- function(add, turn_too = TRUE, setup = function() NULL) {
  open_device()
  setup()
  snapshot(tempfile(fileext = ".png"))  # the GL context exists before the clock starts
  begin_build()
  t0 <- now()
  add()
  build <- now() - t0
  t0 <- now()
  render()
  first <- now() - t0
  turned <- NULL
  if (turn_too) {
    t0 <- now()
    turn(1)
    turned <- now() - t0
  }
  t0 <- now()
  snapshot(png_file(case))
  report(build = build, render = first, turn = turned, snapshot = now() - t0)  # NULL turn: left out
}

scene_case <- function(add) timed_phases(add)

scale_case <- function(kind, n) {
  set.seed(1)
  add <- switch(kind,
    points = {
      x <- rnorm(n); y <- rnorm(n); z <- rnorm(n)
      function() add_points(x, y, z)
    },
    surface = {
      g <- seq(-3, 3, length.out = n)
      heights <- outer(g, g, function(a, b) sin(a) * cos(b) + 0.1 * a * b)
      function() add_surface(g, g, heights, 1)
    },
    spheres = {
      x <- runif(n); y <- runif(n); z <- runif(n)
      r <- runif(n, 0.25, 0.5) / n^(1 / 3)
      col <- grDevices::rgb(runif(n), runif(n), runif(n))
      function() add_spheres(x, y, z, r, col)
    },
    stop("unknown scaling kind ", kind))
  # Both packages look from the same place.
  timed_phases(add, turn_too = FALSE, setup = set_view)
}

if (startsWith(case, "scale-")) {
  parts <- strsplit(case, "-", fixed = TRUE)[[1]]
  scale_case(parts[[2]], as.numeric(parts[[3]]))
  quit(save = "no")
}

switch(case,
  points = {
    x <- read_doubles("points-x"); y <- read_doubles("points-y"); z <- read_doubles("points-z")
    scene_case(function() add_points(x, y, z))
  },
  spheres = {
    x <- read_doubles("spheres-x"); y <- read_doubles("spheres-y"); z <- read_doubles("spheres-z")
    r <- read_doubles("spheres-r")
    rgb <- matrix(read_doubles("spheres-rgb"), ncol = 3)
    col <- grDevices::rgb(rgb[, 1], rgb[, 2], rgb[, 3])
    scene_case(function() add_spheres(x, y, z, r, col))
  },
  surface = , translucent = {
    x <- read_doubles("surface-x"); z <- read_doubles("surface-y")
    y <- matrix(read_doubles("surface-z"), length(x), length(z))
    alpha <- if (case == "translucent") 0.5 else 1
    scene_case(function() add_surface(x, z, y, alpha))
  },
  orbit = {
    open_device()
    heights <- matrix(read_doubles("volcano-z"), 87, 61)
    add_surface(10 * seq_len(87), 10 * seq_len(61), 2 * heights, 1)
    # New files each run, as a user's animation writes them (replacing the
    # last run's files costs every implementation a little more).
    frames_dir <- file.path(out_dir, paste0("orbit-", impl))
    unlink(frames_dir, recursive = TRUE)
    dir.create(frames_dir)
    t0 <- now()
    for (frame in seq_len(360)) {
      turn(frame)
      snapshot(file.path(frames_dir, sprintf("orbit-%03d.png", frame)))
    }
    report(frames = now() - t0)
  },
  open = {
    t0 <- now()
    open_device()
    snapshot(png_file("open"))
    report(open = now() - t0)
  },
  memory = {
    x <- read_doubles("memory-x"); y <- read_doubles("memory-y"); z <- read_doubles("memory-z")
    open_device()
    snapshot(tempfile(fileext = ".png"))
    invisible(gc())
    before <- peak_rss()
    add_points(x, y, z)
    snapshot(png_file("memory"))
    report(bytes = peak_rss() - before)
  },
  stop("unknown case ", case)
)
