# par3dinterp(), spin3d(), play3d() and movie3d(). Interpolated values are
# compared with rgl 1.0.1's, computed in a process of their own by
# tools/animation-references.R (ref/animation-rgl.R).

rgl_values <- eval(parse(test_path("ref", "animation-rgl.R")))

key_matrices <- function() {
  m1 <- rglvtk:::rotation_matrix(pi / 2, 1, 0, 0)
  m1[1:3, 4] <- c(0.5, 0, 0)
  m2 <- rglvtk:::rotation_matrix(pi / 3, 0, 1, 1) %*% rglvtk:::rotation_matrix(pi / 4, 0, 0, 1)
  list(diag(4), m1, m2)
}

local_anim_device <- function(size = 64, env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, size, size), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}

test_that("par3dinterp gives rgl 1.0.1's values at and between key times", {
  local_anim_device()
  M <- key_matrices()
  f <- par3dinterp(times = c(0, 1, 3), userMatrix = M, zoom = c(1, 2, 0.5), FOV = c(30, 60, 10),
                   scale = rbind(c(1, 1, 1), c(2, 1, 1), c(1, 1, 3)))
  g <- par3dinterp(times = c(0, 1, 3), userMatrix = M, zoom = c(1, 2, 0.5), method = "linear",
                   extrapolate = "constant")
  h <- par3dinterp(zoom = c(1, 2, 3, 1), extrapolate = "cycle")
  k <- par3dinterp(zoom = c(1, 2, 3), FOV = c(10, 20, 50), extrapolate = "natural")
  ours <- list()
  for (t in c(0, 0.5, 1, 2.2, 3, 4.5, 7)) ours[[sprintf("f%g", t)]] <- f(t)[c("userMatrix", "scale", "zoom", "FOV")]
  for (t in c(0.5, 2, 5, -1)) ours[[sprintf("g%g", t)]] <- g(t)[c("userMatrix", "zoom")]
  for (t in c(0.5, 2.5, 4.5)) ours[[sprintf("h%g", t)]] <- h(t)["zoom"]
  for (t in c(-1, 1.5, 4)) ours[[sprintf("k%g", t)]] <- k(t)[c("zoom", "FOV")]
  for (name in names(ours)) {
    expect_equal(ours[[name]], rgl_values[[name]], tolerance = 1e-10, ignore_attr = TRUE,
                 label = name)
  }
  # At the key times, the key values themselves.
  expect_equal(f(1)$userMatrix, M[[2]], tolerance = 1e-12)
  expect_equal(f(3)$userMatrix, M[[3]], tolerance = 1e-12)
  expect_equal(f(3)$zoom, 0.5)
  # Oscillation: 3 + 1.5 mirrors 3 - 1.5.
  expect_equal(f(4.5), f(1.5), tolerance = 1e-12)
})

test_that("par3dinterp: rgl's example, list input, dev and subscene, errors", {
  dev <- local_anim_device()
  f <- par3dinterp(zoom = c(1, 2, 3, 1))
  expect_identical(names(f(0)), c("dev", "subscene", "zoom"))
  expect_equal(f(0)$zoom, 1)
  expect_equal(f(1)$zoom, 2)
  expect_equal(f(0.5)$zoom, rgl_values$ex[[1]], tolerance = 1e-12)
  expect_identical(f(0)$dev, dev)
  expect_identical(f(0)$subscene, currentSubscene3d())
  l <- par3dinterp(list(times = c(0, 2), FOV = list(10, 50)), method = "linear")
  expect_equal(l(1)$FOV, 30)
  expect_equal(l(3)$FOV, 30)   # oscillates back
  u <- par3dinterp(userMatrix = array(unlist(key_matrices()), c(4, 4, 3)))
  expect_equal(u(2)$userMatrix, key_matrices()[[3]], tolerance = 1e-12)
  expect_error(par3dinterp(zoom = 1:3, extrapolate = "natural", method = "linear"),
               "'extrapolate' = \"natural\" needs method = \"spline\"")
  expect_error(par3dinterp(), "needs values of userMatrix, scale, zoom or FOV")
  expect_error(par3dinterp(zoom = 1:3, FOV = 1:2), "different numbers of keys \\(zoom: 3, FOV: 2\\)")
  expect_error(par3dinterp(times = c(0, 2, 1), zoom = 1:3), "'times' must increase")
  expect_error(par3dinterp(times = 1:2, zoom = 1:3), "'times' must be 3 finite numbers")
  expect_error(par3dinterp(zoom = c(1, -1)), "'zoom' must be numbers > 0")
  expect_error(par3dinterp(userMatrix = 1:10), "'userMatrix' must be 4 x 4 matrices")
  expect_error(par3dinterp(zoom = 1:2, method = "cubic"), "'method' must be one of")
  expect_error(par3dinterp(list(zoom = 1:2, fov = 1:2)), "unknown entry \"fov\"")
  expect_error(f("a"), "'time' must be one number")
})

test_that("par3dinterp and spin3d with no device open one, as rgl's par3d() would", {
  close_all()
  on.exit(close_all())
  f <- par3dinterp(zoom = c(1, 2, 3, 1))
  expect_identical(cur3d(), f(0)$dev)
  expect_gt(f(0)$dev, 0L)
  close_all()
  s <- spin3d()
  expect_identical(s(1)$dev, cur3d())
  play3d(s, duration = 0.05)
  expect_equal(par3d("userMatrix")[4, 4], 1)
})

test_that("spin3d turns the user matrix at rpm turns a minute, as rgl does", {
  local_anim_device()
  M <- key_matrices()[[3]]
  s <- spin3d(axis = c(1, 1, 0), rpm = 7)
  expect_equal(s(1.7, base = M)$userMatrix, rgl_values$spin, tolerance = 1e-12)
  base <- par3d("userMatrix")
  s <- spin3d(rpm = 10)        # a turn in 6 s, about z
  expect_equal(s(0)$userMatrix, base)
  expect_equal(s(6)$userMatrix, base, tolerance = 1e-12)
  expect_equal(s(1.5)$userMatrix, base %*% rglvtk:::rotation_matrix(pi / 2, 0, 0, 1), tolerance = 1e-12)
  expect_identical(names(s(0)), c("userMatrix", "dev", "subscene"))
  expect_error(spin3d(axis = c(0, 0, 0)), "'axis' must be 3 finite numbers, not all 0")
  expect_error(spin3d(rpm = NA), "'rpm' must be a single finite number")
})

test_that("play3d on an offscreen device calls f with rising times and sets par3d", {
  local_anim_device()
  times <- numeric()
  last <- NULL
  f <- function(time, extra) {
    expect_identical(extra, "passed")
    times <<- c(times, time)
    last <<- spin3d(rpm = 30)(time)
    last
  }
  start <- proc.time()[[3]]
  # As in rgl, the clock starts at startTime and runs until it passes duration.
  result <- withVisible(play3d(f, duration = 1.4, extra = "passed", startTime = 1))
  took <- proc.time()[[3]] - start
  expect_null(result$value)
  expect_false(result$visible)
  expect_gt(length(times), 3)
  expect_true(all(diff(times) > 0))
  expect_gte(min(times), 1)
  expect_lte(max(times), 1.4)
  expect_gte(took, 0.35)
  expect_lt(took, 3)
  expect_equal(par3d("userMatrix"), last$userMatrix, tolerance = 1e-12)
  expect_error(play3d("f"), "'f' must be a function")
  expect_error(play3d(f, duration = -1), "'duration' must be a number >= 0")
  expect_error(play3d(function(t) 1, duration = 1), "must return a list of par3d\\(\\) values")
  # NULL sets nothing (?light3d's example changes the scene itself and returns NULL).
  frames <- 0
  expect_silent(play3d(function(t) {
    frames <<- frames + 1
    NULL
  }, duration = 0.2))
  expect_gt(frames, 0)
  expect_equal(par3d("userMatrix"), last$userMatrix, tolerance = 1e-12)
})

test_that("play3d applies each subscene of f's result, and stops on an interrupt", {
  local_anim_device()
  root <- currentSubscene3d()
  sub <- newSubscene3d("inherit", "replace", "replace")
  useSubscene3d(root)
  f <- function(time) list(zoom = 0.5, FOV = 20, subscene = c(root, sub))
  play3d(f, duration = 0.05)
  for (s in c(root, sub)) {
    expect_equal(par3d("zoom", subscene = s), 0.5)
    expect_equal(par3d("FOV", subscene = s), 20)
  }
  calls <- 0
  g <- function(time) {
    calls <<- calls + 1
    if (calls == 3) tools::pskill(Sys.getpid(), tools::SIGINT)
    list(zoom = 1 / calls)
  }
  start <- proc.time()[[3]]
  got <- tryCatch(play3d(g), interrupt = function(e) "interrupted")
  expect_identical(got, "interrupted")
  expect_lt(proc.time()[[3]] - start, 5)
  expect_lte(calls, 4)
  # The device is usable after the interrupt.
  expect_true(any(abs(par3d("zoom", subscene = root) - 1 / c(calls - 1, calls)) < 1e-12))
  expect_silent(snapshot_pixels("after-interrupt"))
})

identify_frames <- function(gif) {
  length(system2("identify", shQuote(gif), stdout = TRUE))
}

test_that("movie3d makes a GIF through ImageMagick with a frame per step", {
  local_anim_device(48)
  spheres3d(c(-1, 1), 0, 0, radius = 0.6, color = c("red", "blue"))
  dir <- withr::local_tempdir()
  # convert = TRUE: the program, also where the magick package is installed.
  out <- capture.output(cmd <- movie3d(spin3d(rpm = 30), duration = 1, fps = 10, dir = dir,
                                       convert = TRUE))
  expect_true(file.exists(file.path(dir, "movie.gif")))
  expect_identical(identify_frames(file.path(dir, "movie.gif")), 11L)
  # Frames cleaned, no partial file left.
  expect_identical(list.files(dir, all.files = TRUE, no.. = TRUE), "movie.gif")
  expect_match(cmd, "^(convert|magick) -delay 1x10 movie000.png ... movie010.png movie.gif$")
  expect_true(any(grepl("Will create: .*movie.gif", out)))
  # Frames kept, named as rgl names them, and the view turned between them.
  capture.output(movie3d(spin3d(rpm = 30), duration = 0.5, fps = 4, dir = dir, movie = "spin",
                         frames = "f", clean = FALSE, startTime = 0.25, verbose = FALSE))
  expect_setequal(list.files(dir, pattern = "^f"), sprintf("f%03d.png", 1:2))
  expect_identical(identify_frames(file.path(dir, "spin.gif")), 2L)
  a <- png::readPNG(file.path(dir, "f001.png"))
  b <- png::readPNG(file.path(dir, "f002.png"))
  expect_gt(mean(abs(a - b) > 0.1), 0.01)
  # convert = FALSE: frames only.
  expect_false(movie3d(spin3d(), duration = 0.2, fps = 10, dir = dir, movie = "none", frames = "n",
                       convert = FALSE, verbose = FALSE))
  expect_setequal(list.files(dir, pattern = "^n"), c("n000.png", "n001.png", "n002.png"))
  expect_false(file.exists(file.path(dir, "none.gif")))
  # A command template, run in dir.
  cmd <- movie3d(spin3d(), duration = 0.1, fps = 10, dir = dir, movie = "t", frames = "tf",
                 convert = "echo %d %s %s %s > template.txt", verbose = FALSE)
  expect_identical(cmd, "echo 10 tf t gif > template.txt")
  expect_identical(readLines(file.path(dir, "template.txt")), "10 tf t gif")
})

test_that("a 121-frame movie3d of a spinning mesh writes a GIF whose frames turn", {
  local_anim_device(48)
  # A tetrahedron read from an STL file, as a mesh's triangles.
  stl <- tempfile(fileext = ".stl")
  writeLines(c("solid t", unlist(lapply(list(c(1, 3, 2), c(1, 2, 4), c(2, 3, 4), c(3, 1, 4)), function(k) {
    p <- rbind(c(0, 0, 0), c(1, 0, 0), c(0, 1, 0), c(0, 0, 1))[k, ] - 0.3
    c("facet normal 0 0 0", "outer loop", sprintf("vertex %g %g %g", p[, 1], p[, 2], p[, 3]),
      "endloop", "endfacet")
  })), "endsolid t"), stl)
  readSTL(stl, color = "orange")
  dir <- withr::local_tempdir()
  movie3d(spin3d(axis = c(0, 1, 0), rpm = 5), duration = 12, fps = 10, dir = dir, clean = FALSE,
          verbose = FALSE)
  expect_identical(identify_frames(file.path(dir, "movie.gif")), 121L)
  frames <- lapply(c(0, 30, 60, 120), function(i) png::readPNG(file.path(dir, sprintf("movie%03d.png", i))))
  # A quarter and half turn look different; a full turn looks like the start.
  expect_gt(mean(abs(frames[[1]] - frames[[2]]) > 0.1), 0.01)
  expect_gt(mean(abs(frames[[1]] - frames[[3]]) > 0.1), 0.01)
  expect_lt(mean(abs(frames[[1]] - frames[[4]]) > 0.1), 0.002)
})

test_that("an interrupted movie3d leaves no movie, no partial file and no frames", {
  local_anim_device(32)
  spheres3d(0, 0, 0, radius = 1, color = "red")
  dir <- withr::local_tempdir()
  calls <- 0
  f <- function(time) {
    calls <<- calls + 1
    if (calls == 4) tools::pskill(Sys.getpid(), tools::SIGINT)
    spin3d()(time)
  }
  got <- tryCatch(movie3d(f, duration = 2, fps = 10, dir = dir, verbose = FALSE),
                  interrupt = function(e) "interrupted")
  expect_identical(got, "interrupted")
  expect_length(list.files(dir, all.files = TRUE, no.. = TRUE), 0)
  # An error in f does the same; clean = FALSE keeps the frames written.
  g <- function(time) if (time > 0.25) stop("f broke") else spin3d()(time)
  expect_error(movie3d(g, duration = 1, fps = 10, dir = dir, verbose = FALSE), "f broke")
  expect_length(list.files(dir, all.files = TRUE, no.. = TRUE), 0)
  expect_error(movie3d(g, duration = 1, fps = 10, dir = dir, verbose = FALSE, clean = FALSE), "f broke")
  expect_setequal(list.files(dir, all.files = TRUE, no.. = TRUE), sprintf("movie%03d.png", 0:2))
})

test_that("movie3d checks its arguments and what it needs before the first frame", {
  local_anim_device(32)
  dir <- withr::local_tempdir()
  calls <- 0
  f <- function(time) {
    calls <<- calls + 1
    list()
  }
  expect_error(movie3d(f), "'duration' is missing")
  expect_error(movie3d(f, duration = Inf), "'duration' must be a finite number >= 0")
  expect_error(movie3d(f, 1, fps = 0), "'fps' must be greater than 0")
  expect_error(movie3d(f, 1, dir = file.path(dir, "nope")), "'dir' is not an existing directory")
  expect_error(movie3d(f, 1, convert = 3), "'convert' must be NULL, TRUE, FALSE or a command template")
  expect_error(movie3d(f, 1, startTime = 2), "ends before 'startTime'")
  expect_error(movie3d(f, 1, webshot = NA), "'webshot' must be TRUE or FALSE")
  # Nothing on the PATH: no ImageMagick, no ffmpeg.
  withr::with_envvar(c(PATH = dir), {
    if (!requireNamespace("magick", quietly = TRUE)) {
      expect_error(movie3d(f, 1, dir = dir),
                   "the R package 'magick' or ImageMagick's 'magick' or 'convert' program, and none of them was found")
    }
    expect_error(movie3d(f, 1, dir = dir, convert = TRUE), "'magick' or 'convert' program")
    expect_error(movie3d(f, 1, dir = dir, type = "mp4"),
                 "movie3d\\(type = \"mp4\"\\) needs the program 'ffmpeg', which is not installed")
  })
  expect_identical(calls, 0)
  expect_length(list.files(dir), 0)
})

test_that("play3d plays live in a shown window until Ctrl-C, and the prompt returns", {
  user <- local_user_display()
  dir <- withr::local_tempdir()
  ready <- file.path(dir, "ready")
  script <- file.path(dir, "play.R")
  writeLines(c(
    "library(rglvtk)",
    "open3d(windowRect = c(0, 0, 120, 120), offscreen = FALSE)",
    "spheres3d(c(-1, 1), 0, 0, radius = 0.6, color = c('red', 'blue'))",
    "cat('shown', !rglvtk:::rglvtk_device_info()$offscreen, '\\n')",
    "frames <- 0",
    "spin <- spin3d(rpm = 30)",
    sprintf("f <- function(t) { frames <<- frames + 1; if (frames == 5) file.create('%s'); spin(t) }",
            ready),
    "got <- tryCatch({ play3d(f); 'finished' }, interrupt = function(e) 'interrupted')",
    "cat(got, 'after', frames, 'frames\\n')",
    "m <- par3d('userMatrix')",
    "cat('turned', !isTRUE(all.equal(m, spin(0)$userMatrix)), '\\n')",
    "close3d()"), script)
  out <- file.path(dir, "out.txt")
  pid <- as.integer(system(sprintf("DISPLAY=%s %s --vanilla %s > %s 2>&1 & echo $!", user$display,
                                   file.path(R.home("bin"), "Rscript"), shQuote(script), shQuote(out)),
                           intern = TRUE))
  withr::defer(if (process_exists(pid)) tools::pskill(pid, tools::SIGKILL))
  expect_true(wait_until(function() file.exists(ready), 60))
  Sys.sleep(1)
  tools::pskill(pid, tools::SIGINT)   # what Ctrl-C sends
  expect_true(wait_until(function() !process_exists(pid), 20))
  text <- paste(readLines(out), collapse = "\n")
  expect_match(text, "shown TRUE")
  expect_match(text, "interrupted after [0-9]+ frames")
  frames <- as.integer(sub(".*interrupted after ([0-9]+) frames.*", "\\1", text))
  expect_gt(frames, 15)   # a second of live frames, at up to 60 a second
  expect_match(text, "turned TRUE")
})

test_that("movie3d uses the real magick package when it is installed", {
  skip_if_not_installed("magick")
  local_anim_device(32)
  spheres3d(0, 0, 0, radius = 1, color = "red")
  dir <- withr::local_tempdir()
  image <- movie3d(spin3d(), duration = 0.4, fps = 10, dir = dir, verbose = FALSE)
  expect_s3_class(image, "magick-image")
  expect_identical(length(image), 5L)
  expect_identical(list.files(dir, all.files = TRUE, no.. = TRUE), "movie.gif")
  expect_identical(identify_frames(file.path(dir, "movie.gif")), 5L)
})

test_that("movie3d uses the magick package when it is installed (a stand-in here)", {
  # Where the real magick is not installed: a package of that name with its three
  # functions, which record their calls and write the GIF through ImageMagick.
  skip_if(requireNamespace("magick", quietly = TRUE), "the real magick is installed (tested above)")
  lib <- withr::local_tempdir()
  src <- file.path(withr::local_tempdir(), "magick")
  dir.create(file.path(src, "R"), recursive = TRUE)
  writeLines(c("Package: magick", "Version: 0.0.1", "Title: Stand-in", "Description: Stand-in.",
               "License: GPL-2", "Author: test", "Maintainer: test <t@example.org>"),
             file.path(src, "DESCRIPTION"))
  writeLines("export(image_read, image_animate, image_write)", file.path(src, "NAMESPACE"))
  writeLines(c(
    "image_read <- function(path) structure(list(files = normalizePath(path)), class = 'stub')",
    "image_animate <- function(image, fps, loop, dispose) {",
    "  options(stub.animate = list(fps = fps, loop = loop, dispose = dispose)); image$fps <- fps; image }",
    "image_write <- function(image, path) {",
    "  options(stub.write = path)",
    "  system2('convert', c('-delay', paste0('1x', image$fps), shQuote(image$files), shQuote(path)))",
    "  invisible(image) }"), file.path(src, "R", "stub.R"))
  install <- system2(file.path(R.home("bin"), "R"), c("CMD", "INSTALL", "-l", shQuote(lib), shQuote(src)),
                     stdout = TRUE, stderr = TRUE)
  expect_true(file.exists(file.path(lib, "magick", "DESCRIPTION")), info = paste(install, collapse = "\n"))
  withr::local_libpaths(lib, action = "prefix")
  withr::defer(if ("magick" %in% loadedNamespaces()) unloadNamespace("magick"))
  local_anim_device(32)
  spheres3d(0, 0, 0, radius = 1, color = "red")
  dir <- withr::local_tempdir()
  image <- movie3d(spin3d(), duration = 0.4, fps = 10, dir = dir, verbose = FALSE)
  expect_s3_class(image, "stub")
  expect_identical(basename(image$files), sprintf("movie%03d.png", 0:4))
  expect_identical(getOption("stub.animate"), list(fps = 10, loop = 1, dispose = "previous"))
  # Made in the session's temporary directory, then copied into place whole.
  expect_identical(normalizePath(dirname(getOption("stub.write"))), normalizePath(tempdir()))
  expect_match(basename(getOption("stub.write")), "^movie-partial-.*\\.gif$")
  expect_identical(list.files(dir, all.files = TRUE, no.. = TRUE), "movie.gif")
  expect_identical(identify_frames(file.path(dir, "movie.gif")), 5L)
  # convert = TRUE skips magick for the ImageMagick program.
  cmd <- movie3d(spin3d(), duration = 0.1, fps = 10, dir = dir, movie = "im", convert = TRUE,
                 verbose = FALSE)
  expect_match(cmd, "^(convert|magick) -delay 1x10 im000.png im001.png im.gif$")
})
