# rgl.snapshot() writes its file before it returns; with background = TRUE
# (the opt-in, src/device/PngWriter.h, R/snapshot.R) the same bytes are
# written by a thread, in place at every flush point, the atomic-file rules
# of src/device/AtomicFile.h kept, failures reported.

snap_bg <- function(f) rgl.snapshot(f, background = TRUE)

bg_dir <- function(env = parent.frame()) {
  dir <- tempfile("rglvtk-bg-")
  dir.create(dir)
  withr::defer(unlink(dir, recursive = TRUE), envir = env)
  dir
}

png_signature <- as.raw(c(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a))
is_png_file <- function(path) identical(readBin(path, "raw", 8), png_signature)

# A scene whose frames differ as the viewpoint turns.
turning_scene <- function() {
  rgl.bg(color = "white")
  rgl.surface(seq_len(20), seq_len(15), outer(1:20, 1:15, function(a, b) sin(a / 3) * b / 3),
              color = "#339933")
}

test_that("a loop of viewpoints and snapshots writes every frame, byte for byte as without the background", {
  close_all()
  local_device(96, 64)
  turning_scene()
  dir <- bg_dir()
  frames <- function(prefix, background) {
    files <- file.path(dir, sprintf("%s-%02d.png", prefix, 1:8))
    for (k in seq_along(files)) {
      rgl.viewpoint(theta = 20 * k, phi = 15)
      rgl.snapshot(files[k], background = background)
    }
    snapshotWait()
    files
  }
  sync <- frames("sync", FALSE)
  bg <- frames("bg", TRUE)
  expect_false(rglvtk:::rglvtk_snapshot_pending())
  for (k in seq_along(bg)) {
    expect_identical(readBin(bg[k], "raw", 1e6), readBin(sync[k], "raw", 1e6), info = bg[k])
  }
  # The frames really differ: each file holds its own viewpoint.
  expect_false(identical(readBin(bg[1], "raw", 1e6), readBin(bg[2], "raw", 1e6)))
  expect_identical(sort(list.files(dir, all.files = TRUE, no.. = TRUE)),
                   sort(basename(c(sync, bg))))  # no temporaries left
})

test_that("the frame is read back before rgl.snapshot returns: later changes do not reach the file", {
  close_all()
  local_device(64, 64)
  rgl.bg(color = "white")
  dir <- bg_dir()
  f <- file.path(dir, "white.png")
  snap_bg(f)
  rgl.bg(color = "black")
  rgl.points(0, 0, 0)
  snapshotWait()
  img <- png::readPNG(f)
  expect_true(all(img == 1))
})

test_that("the file is in place after rgl.close(), the next snapshot, a texture read and snapshotWait()", {
  close_all()
  dir <- bg_dir()
  # rgl.close()
  rgl.open(width = 300, height = 200, offscreen = TRUE)
  turning_scene()
  f <- file.path(dir, "closed.png")
  snap_bg(f)
  rgl.close()
  expect_false(rglvtk:::rglvtk_snapshot_pending())
  expect_identical(dim(png::readPNG(f)), c(200L, 300L, 3L))
  # the next snapshot: the earlier one is complete when it starts
  local_device(300, 200)
  turning_scene()
  a <- file.path(dir, "a.png")
  b <- file.path(dir, "b.png")
  snap_bg(a)
  snap_bg(b)
  expect_identical(dim(png::readPNG(a)), c(200L, 300L, 3L))
  # a texture read by rglvtk: the snapshot just taken is the texture
  snap_bg(a)
  expect_silent(rgl.surface(1:2, 1:2, matrix(0, 2, 2), texture = a, color = "white"))
  # snapshotWait()
  expect_invisible(snapshotWait())
  expect_false(rglvtk:::rglvtk_snapshot_pending())
  expect_identical(dim(png::readPNG(b)), c(200L, 300L, 3L))
})

test_that("the atomic-file rules hold for background writes", {
  close_all()
  local_device(20, 20)
  dir <- bg_dir()
  # A replaced regular file keeps its mode.
  f <- file.path(dir, "private.png")
  writeLines("old", f)
  Sys.chmod(f, "0600", use_umask = FALSE)
  snap_bg(f)
  snapshotWait()
  expect_true(is_png_file(f))
  expect_identical(format(file.info(f)$mode), "600")
  # A symbolic link is followed: the link stays, its target gets the PNG.
  target <- file.path(dir, "target.png")
  link <- file.path(dir, "link.png")
  writeLines("old", target)
  file.symlink(target, link)
  snap_bg(link)
  snapshotWait()
  expect_identical(Sys.readlink(link), target)
  expect_true(is_png_file(target))
  # A hard-linked file is written in place, before rgl.snapshot() returns.
  h1 <- file.path(dir, "h1.png")
  h2 <- file.path(dir, "h2.png")
  writeLines("old", h1)
  file.link(h1, h2)
  snap_bg(h1)
  expect_true(is_png_file(h2))
  # A character device is written into, never replaced.
  expect_silent(snap_bg("/dev/null"))
  expect_true(file.info("/dev/null")$size == 0)
  # The longest legal basename works.
  long <- file.path(dir, paste0(strrep("x", 251), ".png"))
  snap_bg(long)
  snapshotWait()
  expect_true(is_png_file(long))
  expect_setequal(list.files(dir, all.files = TRUE, no.. = TRUE),
                  c("private.png", "target.png", "link.png", "h1.png", "h2.png", basename(long)))
})

test_that("what is wrong with the target is still an error of rgl.snapshot() itself", {
  close_all()
  local_device(20, 20)
  missing_dir <- file.path(tempfile(), "sub", "x.png")
  expect_error(snap_bg(missing_dir), "cannot write the snapshot.*No such file")
  expect_error(snap_bg(tempdir()), "is a directory")
  expect_false(rglvtk:::rglvtk_snapshot_pending())
})

test_that("a background write that fails is an error naming the file at the next flush point", {
  # A file-size limit makes writes past 64 KiB fail (EFBIG) like a full disk.
  dir <- bg_dir()
  out <- run_r_with_file_limit(c(
    "library(rglvtk); options(rglvtk.display = 'private', rglvtk.png.compression = 0)",
    "rgl.open(400, 400, offscreen = TRUE)",
    sprintf("dir <- '%s'", dir),
    "f <- function() {",
    "  first <- tryCatch(rgl.snapshot(file.path(dir, 'x.png'), background = TRUE), error = conditionMessage)",
    "  wait <- tryCatch(snapshotWait(), error = conditionMessage)",
    "  again <- tryCatch(snapshotWait(), error = conditionMessage)",
    "  rgl.snapshot(file.path(dir, 'y.png'), background = TRUE)",
    "  nxt <- tryCatch(rgl.snapshot(file.path(dir, 'z.png'), background = TRUE), error = conditionMessage)",
    "  rgl.snapshot(file.path(dir, 'w.png'), background = TRUE)",
    "  closing <- tryCatch(rgl.close(), warning = conditionMessage)",
    "  cat('first:', first, '\\n'); cat('wait:', wait, '\\n'); cat('again:', again, '\\n')",
    "  cat('next:', nxt, '\\n'); cat('close:', closing, '\\n')",
    "}",
    "f()",
    "cat('files:', length(list.files(dir, all.files = TRUE, no.. = TRUE)), '\\n')"
  ))
  # rgl.snapshot() itself returned; the failure came with snapshotWait(), once.
  expect_match(out, "first: .*x\\.png")
  expect_match(out, "wait: an earlier snapshot, written in the background, failed: writing the snapshot to '.*x\\.png' .* failed")
  expect_match(out, "again: TRUE")
  # The next snapshot reports y.png's failure and writes nothing itself.
  expect_match(out, "next: an earlier snapshot.*y\\.png")
  # rgl.close() warns about w.png and closes.
  expect_match(out, "close: an earlier snapshot.*w\\.png")
  expect_match(out, "files: 0")
})

test_that("a snapshot is complete on the next top-level line of an Rscript file", {
  expect_true("rglvtk.snapshots" %in% getTaskCallbackNames())
  f <- tempfile(fileext = ".png")
  # Level 9 of a 1200 x 1200 noisy frame takes a while to encode.
  res <- run_r(c(
    "options(rglvtk.display = 'private', rglvtk.png.compression = 9)",
    "rgl.open(1200, 1200, offscreen = TRUE); set.seed(1)",
    "rgl.points(rnorm(2e5), rnorm(2e5), rnorm(2e5), color = rainbow(2e5))",
    sprintf("rgl.snapshot('%s', background = TRUE)", f),
    sprintf("cat('size:', paste(dim(png::readPNG('%s')), collapse = 'x'), '\\n')", f)))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "size: 1200x1200x3")
})

test_that("forked children see the parent's last snapshot and write their own at once", {
  # In a subprocess with a timeout, as test-fork.R: fork failures are hangs.
  dir <- bg_dir()
  res <- run_r(c(
    "options(rglvtk.display = 'private', rglvtk.png.compression = 9)",
    "rgl.open(600, 600, offscreen = TRUE); set.seed(1)",
    "rgl.points(rnorm(1e5), rnorm(1e5), rnorm(1e5), color = rainbow(1e5))",
    sprintf("dir <- '%s'", dir),
    "out <- local({",
    "  rgl.snapshot(file.path(dir, 'parent.png'), background = TRUE)",
    "  parallel::mclapply(1:2, function(i) tryCatch({",
    "    seen <- dim(png::readPNG(file.path(dir, 'parent.png')))",
    "    rgl.open(32, 32, offscreen = TRUE)",
    "    f <- file.path(dir, sprintf('child-%d.png', i))",
    "    rgl.snapshot(f, background = TRUE)",
    "    own <- dim(png::readPNG(f))  # no flush point in between: written at once",
    "    rgl.quit()",
    "    paste(c(seen, own), collapse = 'x')",
    "  }, error = function(e) paste('child error:', conditionMessage(e))), mc.cores = 2)",
    "})",
    "cat(paste('child', unlist(out)), sep = '\\n')",
    "rgl.snapshot(file.path(dir, 'after.png'), background = TRUE); snapshotWait()",
    "cat('after', paste(dim(png::readPNG(file.path(dir, 'after.png'))), collapse = 'x'), '\\n')"),
    timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  expect_identical(regmatches(res$output, gregexpr("child [^\n]*", res$output))[[1]],
                   rep("child 600x600x3x32x32x3", 2))
  expect_match(res$output, "after 600x600x3")
})

test_that("while knitr runs a document the file is there when rgl.snapshot returns, whatever 'background' says", {
  close_all()
  local_device(300, 300)
  turning_scene()
  dir <- bg_dir()
  withr::with_options(list(knitr.in.progress = TRUE), {
    f <- file.path(dir, "knitr.png")
    snap_bg(f)
    expect_false(rglvtk:::rglvtk_snapshot_pending())
    expect_identical(dim(png::readPNG(f)), c(300L, 300L, 3L))
  })
  expect_error(rgl.snapshot(f, background = NA), "'background' must be TRUE or FALSE")
  expect_error(rgl.snapshot(f, background = "yes"), "'background'")
})

test_that("by default the PNG is complete when rgl.snapshot() returns, inside a function and in a loop", {
  close_all()
  # Level 9 of a large noisy frame takes long to encode: a write left to a
  # thread would still be in flight when the call returns.
  withr::local_options(list(rglvtk.png.compression = 9))
  local_device(800, 600)
  set.seed(1)
  rgl.points(rnorm(1e5), rnorm(1e5), rnorm(1e5), color = rainbow(1e5))
  dir <- bg_dir()
  shot_and_read <- function(f) {
    rgl.snapshot(f)
    pending <- rglvtk:::rglvtk_snapshot_pending()
    c(pending = pending, dim = dim(png::readPNG(f))[1:2])
  }
  expect_equal(shot_and_read(file.path(dir, "one.png")), c(pending = 0, dim1 = 600, dim2 = 800))
  withr::local_options(list(rglvtk.png.compression = 1))
  ok <- vapply(1:10, function(k) {
    f <- file.path(dir, sprintf("loop-%02d.png", k))
    rgl.viewpoint(theta = 36 * k, phi = 20)
    rgl.snapshot(f)
    !rglvtk:::rglvtk_snapshot_pending() && identical(dim(png::readPNG(f)), c(600L, 800L, 3L))
  }, logical(1))
  expect_true(all(ok))
  f3 <- file.path(dir, "three.png")
  expect_identical(dim(local({ snapshot3d(f3); png::readPNG(f3) })), c(600L, 800L, 3L))
})

test_that("snapshot3d() returns once its PNG is complete: its value can be read at once", {
  close_all()
  local_device(400, 300)
  turning_scene()
  snap_bg(tempfile(fileext = ".png"))  # an earlier opt-in write in flight
  expect_identical(dim(png::readPNG(snapshot3d())), c(300L, 400L, 3L))
  expect_false(rglvtk:::rglvtk_snapshot_pending())
})
