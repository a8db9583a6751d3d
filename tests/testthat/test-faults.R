test_that("300 open / draw / snapshot / close cycles grow the memory by less than 20 MB", {
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rss <- function() as.numeric(gsub('[^0-9]', '', grep('VmRSS', readLines('/proc/self/status'), value = TRUE))) / 1024",
    "fds <- function() length(list.files('/proc/self/fd'))",
    "f <- tempfile(fileext = '.png'); x <- rnorm(1e4); y <- rnorm(1e4); z <- rnorm(1e4)",
    "cycle <- function() { rgl.open(64, 64); rgl.points(x, y, z); rgl.spheres(0, 0, 0, radius = 0.5)",
    "  rgl.snapshot(f); rgl.close() }",
    "for (i in 1:30) cycle()  # warm-up: caches, shader compilation, Xvfb",
    "invisible(gc()); r0 <- rss(); f0 <- fds()",
    "for (i in 1:300) cycle()",
    "invisible(gc()); r1 <- rss(); f1 <- fds()",
    "cat(sprintf('growth %.1f MB fds %d\\n', r1 - r0, f1 - f0))"
  ), env = "DISPLAY=", timeout = 600)
  expect_identical(res$status, 0L, info = res$output)
  growth <- as.numeric(sub(".*growth ([-0-9.]+) MB.*", "\\1", res$output))
  fds <- as.integer(sub(".*fds (-?\\d+).*", "\\1", res$output))
  expect_lt(growth, 20)
  expect_lte(fds, 0)  # no file descriptor (X connection, GL context) left behind
})

test_that("an interrupt during a 360-frame loop leaves the device usable", {
  dir <- tempfile("frames")
  dir.create(dir)
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rgl.open(160, 120); example(rgl.surface, package = 'rglvtk', echo = FALSE)",
    sprintf("dir <- '%s'", dir),
    "done <- 0",
    "# Ctrl-C at frame 100: the same SIGINT a terminal sends.",
    "r <- tryCatch({ for (i in 1:360) { rgl.viewpoint(i, i * 60 / 360, interactive = FALSE)",
    "  if (i == 100) tools::pskill(Sys.getpid(), tools::SIGINT)",
    "  rgl.snapshot(file.path(dir, sprintf('f%03d.png', i))); done <- i }; 'finished' },",
    "  interrupt = function(e) 'interrupted')",
    "cat('result', r, 'after', done, 'frames\\n')",
    "rgl.viewpoint(theta = 45); f <- tempfile(fileext = '.png'); rgl.snapshot(f)",
    "cat('dim', dim(png::readPNG(f)), '\\n')"
  ), env = "DISPLAY=")
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "result interrupted")
  expect_match(res$output, "dim 120 160 3")
  # No frame half written: every PNG on disk reads back.
  for (f in list.files(dir, full.names = TRUE)) expect_identical(dim(png::readPNG(f)), c(120L, 160L, 3L))
})
