# After fork (parallel::mclapply) a child never touches the parent's X
# connection, GL contexts or private Xvfb; it opens its own. Each case runs in
# a subprocess with a timeout: the failures this guards against are hangs
# (llvmpipe's threads do not survive fork) and xcb aborts.

# Four children, two at a time (mc.preschedule = FALSE forks one per task):
# R CMD check limits a test to two cores (_R_CHECK_LIMIT_CORES_).
test_that("four mclapply children render frames on their own; the parent's device still works", {
  dir <- tempfile("rglvtk-fork-")
  dir.create(dir)
  withr::defer(unlink(dir, recursive = TRUE))
  colours <- c("red", "green", "blue", "yellow")
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rgl.open(64, 48, offscreen = TRUE); rgl.viewpoint()",
    "rgl.spheres(0, 0, 0, radius = 1, color = 'magenta', lit = FALSE)",
    sprintf("rgl.snapshot('%s')", file.path(dir, "parent-before.png")),
    "xvfb <- rglvtk:::rglvtk_display_info()$pid",
    "out <- parallel::mclapply(1:4, function(i) tryCatch({",
    "  inherited <- rgl.cur()",
    "  rgl.open(64, 48, offscreen = TRUE); rgl.viewpoint()",
    sprintf("  rgl.spheres(0, 0, 0, radius = 1, color = c(%s)[i], lit = FALSE)",
            paste0("'", colours, "'", collapse = ", ")),
    sprintf("  rgl.snapshot(file.path('%s', sprintf('child-%%d.png', i)))", dir),
    "  info <- rglvtk:::rglvtk_display_info()",
    "  rgl.quit()",
    "  sprintf('child %d inherited %d own-xvfb %d', i, inherited, info$pid)",
    "}, error = function(e) paste('child error:', conditionMessage(e))), mc.cores = 2, mc.preschedule = FALSE)",
    "cat(unlist(out), sep = '\\n')",
    "cat('parent-xvfb', xvfb, 'alive', tools::pskill(xvfb, 0L), '\\n')",
    "cat('parent-cur', rgl.cur(), '\\n')",
    "rgl.spheres(0, 0, 0, radius = 1, color = 'cyan', lit = FALSE)",
    sprintf("rgl.snapshot('%s')", file.path(dir, "parent-after.png"))
  ), timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  expect_no_match(res$output, "child error")
  # Children start with no devices and use their own private servers.
  parent_xvfb <- sub(".*parent-xvfb (\\d+).*", "\\1", res$output)
  for (i in 1:4) {
    expect_match(res$output, sprintf("child %d inherited 0 own-xvfb \\d+", i))
    child_xvfb <- sub(sprintf(".*child %d inherited 0 own-xvfb (\\d+).*", i), "\\1", res$output)
    expect_false(identical(child_xvfb, parent_xvfb))
  }
  expect_match(res$output, "parent-xvfb \\d+ alive TRUE")
  expect_match(res$output, "parent-cur 1")
  rgb <- list(red = c(255, 0, 0), green = c(0, 255, 0), blue = c(0, 0, 255),
              yellow = c(255, 255, 0))
  for (i in 1:4) {
    img <- png::readPNG(file.path(dir, sprintf("child-%d.png", i))) * 255
    expect_identical(dim(img), c(48L, 64L, 3L))
    expect_gt(share_of_colour(img, rgb[[colours[i]]]), 0.1)
    expect_identical(share_of_colour(img, rgb[[colours[i]]]) + share_of_colour(img, c(0, 0, 0)), 1)
  }
  before <- png::readPNG(file.path(dir, "parent-before.png")) * 255
  after <- png::readPNG(file.path(dir, "parent-after.png")) * 255
  expect_gt(share_of_colour(before, c(255, 0, 255)), 0.1)
  # The cyan sphere over the magenta one: the parent drew both after the children.
  expect_gt(share_of_colour(after, c(0, 255, 255)), 0.1)
  expect_identical(share_of_colour(after, c(0, 255, 255)) + share_of_colour(after, c(0, 0, 0)), 1)
})

test_that("a child's rgl.quit() and rgl.close() leave the parent's devices and Xvfb alone", {
  f <- tempfile(fileext = ".png")
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "rgl.open(40, 30, offscreen = TRUE)",
    "rgl.open(40, 30, offscreen = TRUE)",
    "xvfb <- rglvtk:::rglvtk_display_info()$pid",
    "out <- parallel::mclapply(1:2, function(i) {",
    "  r <- tryCatch(rgl.close(), error = conditionMessage)",
    "  rgl.quit()",
    "  sprintf('child cur %d ids %d close: %s', rgl.cur(), length(rglvtk:::rglvtk_device_ids()), r)",
    "}, mc.cores = 2)",
    "cat(unlist(out), sep = '\\n')",
    "Sys.sleep(0.3)",
    "cat('parent-xvfb alive', tools::pskill(xvfb, 0L), '\\n')",
    "cat('parent ids', rglvtk:::rglvtk_device_ids(), '\\n')",
    sprintf("rgl.snapshot('%s'); rgl.set(1); rgl.snapshot('%s')", f, f),
    "rgl.quit()",
    "cat('after quit alive', tools::pskill(xvfb, 0L), '\\n')"
  ), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "child cur 0 ids 0 close: no device is open")
  expect_match(res$output, "parent-xvfb alive TRUE")
  expect_match(res$output, "parent ids 1 2")
  expect_identical(dim(png::readPNG(f)), c(30L, 40L, 3L))
  # Only the process that started the server stops it.
  expect_match(res$output, "after quit alive FALSE")
})

test_that("children of a parent on a shown window render offscreen on their own connection", {
  user <- local_user_display()
  dir <- tempfile("rglvtk-fork-")
  dir.create(dir)
  withr::defer(unlink(dir, recursive = TRUE))
  res <- run_r(c(
    "rgl.open(40, 30)",
    "rgl.spheres(0, 0, 0, radius = 1, color = 'red', lit = FALSE)",
    "out <- parallel::mclapply(1:2, function(i) tryCatch({",
    "  rgl.open(40, 30, offscreen = TRUE)",
    "  rgl.spheres(0, 0, 0, radius = 1, color = 'green', lit = FALSE)",
    sprintf("  rgl.snapshot(file.path('%s', sprintf('child-%%d.png', i)))", dir),
    "  info <- rglvtk:::rglvtk_display_info()",
    "  sprintf('child on %s private %s', info$name, info$private)",
    "}, error = function(e) paste('child error:', conditionMessage(e))), mc.cores = 2)",
    "cat(unlist(out), sep = '\\n')",
    sprintf("rgl.snapshot('%s')", file.path(dir, "parent.png"))
  ), env = paste0("DISPLAY=", user$display), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, sprintf("child on %s private FALSE", user$display))
  for (i in 1:2) {
    img <- png::readPNG(file.path(dir, sprintf("child-%d.png", i))) * 255
    expect_gt(share_of_colour(img, c(0, 255, 0)), 0.1)
  }
  expect_gt(share_of_colour(png::readPNG(file.path(dir, "parent.png")) * 255, c(255, 0, 0)), 0.1)
})
