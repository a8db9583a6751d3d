# The classic-script harness: textures, running one script of tests/testthat/classic/,
# and the perturbed variants used to calibrate the picture comparison.
#
# This file is sourced by the test suite (rglvtk) and by tools/classic-references.R
# (rgl 1.0.1), so it calls no function of either package by namespace: the scripts
# find rgl.* on the search path of whichever process runs them.

# --- Textures -------------------------------------------------------------------
# Classic scripts read textures with system.file("textures/...", package = "rgl").
# rgl's own PNGs may not be copied into this project, so the harness paints look-alikes
# here from code and the scripts read them from `texture_dir`. The pictures use no
# random numbers (a hash of the pixel position instead), so they are the same in every
# process and do not touch the scripts' RNG state.

# Pseudo-random values in [0, 1) from integer coordinates, the usual shader hash.
texture_hash <- function(i, j) {
  v <- sin(i * 12.9898 + j * 78.233) * 43758.5453
  v - floor(v)
}

# Value noise: the hash on a coarse lattice, bilinearly interpolated up to n x n.
texture_noise <- function(n, cells) {
  lattice <- outer(0:cells, 0:cells, texture_hash)
  u <- seq(0, cells, length.out = n + 1)[-(n + 1)]
  i0 <- floor(u)
  f <- u - i0
  f <- f * f * (3 - 2 * f)
  rows <- lattice[i0 + 1, , drop = FALSE] * (1 - f) + lattice[i0 + 2, , drop = FALSE] * f
  t(t(rows[, i0 + 1]) * (1 - f) + t(rows[, i0 + 2]) * f)
}

# Writes an array [row, column, channel] in [0, 1] (or a matrix for grey) as PNG.
write_texture <- function(x, file) {
  png::writePNG(pmin(pmax(x, 0), 1), file)
  file
}

# Paints the four textures the classic scripts use into `dir` and returns `dir`:
#   bump_dust.png  64 x 64 RGB   light grey with darker dust speckles (regression demo)
#   particle.png   32 x 32 grey  a soft radial blob, used as alpha (sprites, lsystem)
#   world.png     128 x 64 RGB   blue sea, green and brown land, white poles
#   sunsleep.png  128 x 64 RGB   an evening sky with a low sun (environment sphere)
make_classic_textures <- function(dir = file.path(tempdir(), "classic-textures")) {
  dir.create(dir, showWarnings = FALSE, recursive = TRUE)

  dust <- 0.62 + 0.18 * texture_noise(64, 8) + 0.1 * texture_noise(64, 32)
  speck <- outer(1:64, 1:64, texture_hash) > 0.93
  dust[speck] <- dust[speck] - 0.35
  write_texture(array(c(dust, dust * 0.97, dust * 0.92), c(64, 64, 3)),
                file.path(dir, "bump_dust.png"))

  r <- sqrt(outer((1:32 - 16.5)^2, (1:32 - 16.5)^2, "+")) / 16
  write_texture(exp(-4 * r^2) * (r < 1), file.path(dir, "particle.png"))

  land <- texture_noise(128, 6)[1:64, ] + 0.35 * texture_noise(128, 16)[65:128, ]
  lat <- abs(seq(-1, 1, length.out = 64))
  is_land <- land > 0.7
  is_ice <- matrix(lat > 0.85, 64, 128)
  high <- land > 0.9
  red <- ifelse(is_land, ifelse(high, 0.55, 0.2), 0.05)
  green <- ifelse(is_land, ifelse(high, 0.42, 0.55), 0.2)
  blue <- ifelse(is_land, ifelse(high, 0.2, 0.15), 0.6 + 0.2 * land)
  red[is_ice] <- green[is_ice] <- blue[is_ice] <- 0.95
  write_texture(array(c(red, green, blue), c(64, 128, 3)), file.path(dir, "world.png"))

  # Rows run from the zenith (top) to below the horizon (bottom).
  height <- matrix(seq(1, 0, length.out = 64), 64, 128)
  sun <- exp(-(outer((1:64 - 40)^2, (1:128 - 90)^2, "+")) / 30)
  clouds <- texture_noise(128, 10)[1:64, ] * (height > 0.45)
  red <- 0.1 + 0.85 * (1 - height)^2 + sun + 0.15 * clouds
  green <- 0.1 + 0.45 * (1 - height)^3 + 0.8 * sun + 0.1 * clouds
  blue <- 0.35 + 0.3 * height + 0.3 * sun + 0.1 * clouds
  ground <- height < 0.32
  red[ground] <- 0.12
  green[ground] <- 0.1
  blue[ground] <- 0.16
  write_texture(array(c(red, green, blue), c(64, 128, 3)), file.path(dir, "sunsleep.png"))

  dir
}

# --- Running a script ----------------------------------------------------------------

classic_script_dir <- function() {
  candidates <- c("classic", file.path("tests", "testthat", "classic"))
  hit <- candidates[dir.exists(candidates)]
  if (length(hit) == 0) stop("tests/testthat/classic not found from ", getwd())
  normalizePath(hit[1])
}

# Named vector of the scripts' paths, named by file name without ".R".
classic_scripts <- function(dir = classic_script_dir()) {
  files <- sort(list.files(dir, pattern = "\\.R$", full.names = TRUE))
  stats::setNames(files, sub("\\.R$", "", basename(files)))
}

# The functions through which scripts draw: the harness wraps them (see
# classic_wrapper()) in whichever package is attached.
classic_drawing_functions <- c("rgl.points", "rgl.lines", "rgl.triangles", "rgl.quads",
                               "rgl.spheres", "rgl.sprites", "rgl.surface", "rgl.texts",
                               "rgl.bbox", "rgl.bg", "rgl.material")

# Classic semantics on rgl 1.0.1, which changed three things since 0.64-0.92 that these
# scripts use. In the rgl process the references are drawn with the classic meaning
# restored, and nothing else is changed:
# - classic rgl.material() had size = 1 (1.0.1: size = 3, so its points are 3 pixels):
#   size = 1 unless given;
# - classic used `size` as the line width too (1.0.1 reads a new `lwd`): lwd = size;
# - classic rgl.surface() read heights given as a plain vector column by column, y[ix, iz]
#   (src/Surface.cpp: in_y[iz * nx + ix]); 1.0.1 fills the matrix by row
#   (matrix(y, nx, nz, byrow = TRUE), since 2022): the vector becomes matrix(y, nx, nz).
classic_material_on_rgl <- function(args, fun = "") {
  given <- names(args)
  if (is.null(given)) given <- rep("", length(args))
  if (!"size" %in% given) args$size <- 1
  if (!"lwd" %in% given) args$lwd <- args$size
  if (fun == "rgl.surface") {
    # x, z, y: by name, else the unnamed arguments in that order.
    unnamed <- which(given == "")
    at <- function(name, k) if (name %in% given) match(name, given) else unnamed[k]
    ix <- at("x", 1)
    iz <- at("z", 2)
    iy <- at("y", 3)
    if (!is.na(iy) && !is.matrix(args[[iy]]) && !is.matrix(args[[ix]]) &&
        !is.matrix(args[[iz]])) {
      args[[iy]] <- matrix(args[[iy]], length(args[[ix]]), length(args[[iz]]))
    }
  }
  args
}

# A drawing function as the harness calls it: all arguments are evaluated first, left to
# right as written (classic rgl forced x, y, z, then radius; rgl 1.0.1 forces y, z, x and
# rglvtk x, y, z, radius, so rnorm() written into a call would otherwise draw different
# numbers in each), then handed over by value.
classic_wrapper <- function(real, on_rgl, fun = "") {
  force(real)
  force(fun)
  function(...) {
    args <- list(...)
    if (on_rgl) args <- classic_material_on_rgl(args, fun)
    do.call(real, args)
  }
}

# Runs one classic script on the current device, as classic users ran them: the device is
# open, the script draws on it. The script's variables live in a fresh environment whose
# parent is the global one, so rgl.* resolve to whichever package is attached (a function
# the package lacks stays missing, and the script stops there as it would for a user).
#
# `perturb` makes a calibration variant (see classic_variants()):
#   before  an expression evaluated in the script's environment before the script
#   after   an expression evaluated after it
#   fun, n, change   the n-th call of the function named `fun` has its arguments passed
#           through `change` (a function of the argument list); change = NULL drops the call
# `bindings` are further variables or functions for the script's environment
# (tools/classic-mirror-check.R gives rgl's own scripts a system.file() and rgl.open()).
run_classic_script <- function(file, texture_dir, perturb = NULL, bindings = list()) {
  env <- new.env(parent = globalenv())
  env$texture_dir <- texture_dir
  for (b in names(bindings)) env[[b]] <- bindings[[b]]
  on_rgl <- "rgl" %in% loadedNamespaces()
  if (!on_rgl) env$sm.density <- sm_density_without_rgl
  for (f in classic_drawing_functions) {
    if (exists(f, envir = globalenv(), mode = "function")) {
      env[[f]] <- classic_wrapper(get(f, envir = globalenv(), mode = "function"), on_rgl, f)
    }
  }
  if (!is.null(perturb$fun)) {
    real <- get(perturb$fun, envir = env, mode = "function")
    calls <- 0
    env[[perturb$fun]] <- function(...) {
      calls <<- calls + 1
      args <- list(...)
      if (calls == perturb$n) {
        if (is.null(perturb$change)) return(invisible(NULL))
        args <- perturb$change(args)
      }
      do.call(real, args)
    }
  }
  if (!is.null(perturb$before)) eval(perturb$before, env)
  sys.source(file, envir = env, keep.source = FALSE)
  if (!is.null(perturb$after)) eval(perturb$after, env)
  invisible(env)
}

# sm 2.2-5.7's sm.density() on two-column data asks requireNamespace("rgl") even with
# display = "none" (sm.density.2d tests `display == "rgl" & !requireNamespace(...)` with a
# non-short-circuit `&`), which loads rgl into the process. In an rglvtk process the
# harness runs sm.density with that question answered "no" for the packages that only
# display = "rgl" uses: the estimate is the same, and rgl and rglvtk never meet in one
# process.
sm_density_without_rgl <- function(...) {
  display_only <- c("rgl", "rpanel", "tkrplot", "tcltk")
  env <- new.env(parent = asNamespace("sm"))
  env$requireNamespace <- function(package, ...) {
    if (package %in% display_only) FALSE else base::requireNamespace(package, ...)
  }
  for (f in c("sm.density", "sm.density.2d")) {
    fun <- get(f, envir = asNamespace("sm"))
    environment(fun) <- env
    assign(f, fun, envir = env)
  }
  env$sm.density(...)
}

# --- Calibration variants -------------------------------------------------------------
# Each variant is a script run with a perturbation. The references tool renders them with
# rgl 1.0.1 into ref/classic/variants/<name>.png; test-classic.R checks that the comparison
# accepts the "accept" ones and rejects the "reject" ones against the script's reference,
# and renders the "reject" ones with rglvtk as well, against rglvtk's own unperturbed
# picture. `rgl_only` variants need rgl functions (par3d) or a larger window
# (`supersample`: rendered that many times larger, then averaged down) and are rendered
# by rgl alone.
classic_variants <- function() {
  list(
    # Things a person would call the same picture.
    "texts-serif" = list(
      script = "texts", expect = "accept", rgl_only = TRUE,
      why = "labels in another font family",
      perturb = list(before = quote(par3d(family = "serif")))),
    "light-moved-slightly" = list(
      script = "spheres", expect = "accept",
      why = "the headlight 8 degrees off: a small shading difference",
      perturb = list(after = quote({
        rgl.clear(type = "lights")
        rgl.light(theta = 8, phi = 8)
      }))),
    "hist3d-turned-1deg" = list(
      script = "hist3d", expect = "accept",
      why = "the view turned by 1 degree: edges move by a pixel",
      perturb = list(after = quote(rgl.viewpoint(theta = 41, phi = 40)))),
    "surface-supersampled" = list(
      script = "surface-volcano", expect = "accept", rgl_only = TRUE,
      why = "rendered at 512 x 512 and averaged down: other anti-aliasing",
      supersample = 2, perturb = NULL),

    # Things a person would call a different picture.
    "primitives-quad-missing" = list(
      script = "primitives", expect = "reject",
      why = "one rgl.quads call (the floor) left out",
      perturb = list(fun = "rgl.quads", n = 1, change = NULL)),
    "spheres-unlit" = list(
      script = "spheres", expect = "reject",
      why = "the lights cleared after drawing: lit sides black",
      perturb = list(after = quote(rgl.clear(type = "lights")))),
    "primitives-triangles-moved" = list(
      script = "primitives", expect = "reject",
      why = "the triangles shifted by a quarter of the scene's width",
      perturb = list(fun = "rgl.triangles", n = 1, change = function(a) {
        a[[1]] <- a[[1]] + 1
        a
      })),
    "bg-holo-sphere-default-colour" = list(
      script = "bg-holo", expect = "reject",
      why = "the white sphere drawn in rglvtk's old default colour #666699",
      perturb = list(fun = "rgl.spheres", n = 1, change = function(a) {
        a$color <- "#666699"
        a
      })),
    "hist3d-turned-20deg" = list(
      script = "hist3d", expect = "reject",
      why = "the view turned by 20 degrees",
      perturb = list(after = quote(rgl.viewpoint(theta = 60, phi = 40))))
  )
}
