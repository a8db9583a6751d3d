# Ctrl-C is never lost (base/Interrupt.h): long work checks between its
# steps, and AtomicFile checks once more before it puts a file in place, so
# an interrupted writer leaves the old file byte for byte and R gets its
# interrupt. The interrupt is raised from inside the work at a known check
# (rglvtk_test_raise_interrupt_at(n): SIGINT, as a terminal sends), so the
# tests do not depend on the machine's speed. Each runs in its own R
# process: a lost interrupt there cannot stop the suite.

interrupt_script <- function(body) {
  c("options(rglvtk.display = 'private')",
    "rgl.open(200, 200, offscreen = TRUE)",
    "set.seed(1); n <- 2e5",
    "rgl.triangles(rnorm(3 * n), rnorm(3 * n), rnorm(3 * n), color = 'red')",
    "d <- tempfile(); dir.create(d)",
    # Runs `expr` with SIGINT raised at the n-th check; says what happened.
    "try_interrupt <- function(label, expr, at = 1) {",
    "  rglvtk:::rglvtk_test_raise_interrupt_at(at)",
    "  r <- tryCatch({ force(expr); 'finished' }, interrupt = function(e) 'interrupted',",
    "                error = function(e) paste('error', conditionMessage(e)))",
    "  rglvtk:::rglvtk_test_raise_interrupt_at(0)",
    "  cat(label, r, '\\n')",
    "}",
    "old <- function(f) { writeLines('old content', f); f }",
    "is_old <- function(f) identical(readLines(f, warn = FALSE), 'old content')",
    body)
}

test_that("an interrupted writer keeps the old file byte for byte, leaves nothing behind, and R gets the interrupt", {
  res <- run_r(interrupt_script(c(
    "files <- c(png = 'a.png', eps = 'v.eps', pdf = 'v.pdf', svg = 'v.svg', obj = 'm.obj',",
    "           ply = 'm.ply', stl = 'm.stl', vtp = 'm.vtp', gltf = 'm.gltf')",
    "for (f in files) old(file.path(d, f))",
    "p <- function(k) file.path(d, files[[k]])",
    # At the first check: the writer's first step, or its commit.
    "try_interrupt('png', rgl.snapshot(p('png')))",
    "try_interrupt('eps', rgl.postscript(p('eps'), fmt = 'eps'))",
    "try_interrupt('pdf', rgl.postscript(p('pdf'), fmt = 'pdf'))",
    "try_interrupt('svg', rgl.postscript(p('svg'), fmt = 'svg'))",
    "try_interrupt('obj', writeOBJ(p('obj')))",
    "try_interrupt('ply', writePLY(p('ply')))",
    "try_interrupt('stl', writeSTL(p('stl')))",
    "try_interrupt('vtp', writeVTK(p('vtp')))",
    # Mid-way through composing: the 20th check of thousands.
    "try_interrupt('obj-midway', writeOBJ(p('obj')), at = 20)",
    "try_interrupt('eps-midway', rgl.postscript(p('eps'), fmt = 'eps'), at = 20)",
    "cat('old', vapply(names(files)[names(files) != 'gltf'], function(k) is_old(p(k)), NA), '\\n')",
    "cat('entries', length(list.files(d, all.files = TRUE, no.. = TRUE)), '\\n')",
    # The device still works, and a writer not interrupted replaces the file.
    "rgl.snapshot(p('png')); cat('after', dim(png::readPNG(p('png')))[1:2], '\\n')",
    "writeOBJ(p('obj')); cat('obj-after', readLines(p('obj'), 1), '\\n')")), timeout = 180)
  expect_identical(res$status, 0L, info = res$output)
  for (w in c("png", "eps", "pdf", "svg", "obj", "ply", "stl", "vtp", "obj-midway", "eps-midway")) {
    expect_match(res$output, paste0("(^|\n)", w, " interrupted"), info = res$output)
  }
  expect_match(res$output, "old TRUE TRUE TRUE TRUE TRUE TRUE TRUE TRUE \n", fixed = TRUE)
  expect_match(res$output, "entries 9")
  expect_match(res$output, "after 200 200")
  expect_match(res$output, "obj-after # written by rglvtk")
})

test_that("an interrupt during a step that cannot stop is raised when it ends, never dropped", {
  # The SIGINT arrives before the write starts (during R code): the writer's
  # own checks see it, the old file stays, and the tryCatch gets it.
  res <- run_r(interrupt_script(c(
    "f <- old(file.path(d, 'v.eps'))",
    "r <- tryCatch({",
    "  tools::pskill(Sys.getpid(), tools::SIGINT)",
    "  rgl.postscript(f, fmt = 'eps')",
    "  'finished'",
    "}, interrupt = function(e) 'interrupted')",
    "cat('result', r, 'old', is_old(f), '\\n')")), timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "result interrupted old TRUE")
})

test_that("an interrupted large build adds nothing to the scene", {
  res <- run_r(interrupt_script(c(
    "before <- nrow(rgl.ids())",
    "x <- rnorm(3e6)",
    "try_interrupt('points', rgl.points(x, x, x))",
    "try_interrupt('coloured', rgl.points(x, x, x, color = rainbow(3e6)), at = 4)",
    "cat('shapes', nrow(rgl.ids()) - before, '\\n')",
    "rgl.points(x[1:10], x[1:10], x[1:10]); cat('shapes-after', nrow(rgl.ids()) - before, '\\n')")),
    timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "points interrupted")
  expect_match(res$output, "coloured interrupted")
  expect_match(res$output, "shapes 0 ")
  expect_match(res$output, "shapes-after 1 ")
})

test_that("a worker thread's write is never stopped by R's interrupt check", {
  # background = TRUE: the frame is put in place by the worker thread, whose
  # check before the commit always says no (base/Interrupt.h), so it lands.
  res <- run_r(interrupt_script(c(
    "f <- old(file.path(d, 'bg.png'))",
    "rgl.snapshot(f, background = TRUE); snapshotWait()",
    "cat('png', identical(readBin(f, 'raw', 4)[2:4], charToRaw('PNG')), '\\n')")), timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "png TRUE")
})
