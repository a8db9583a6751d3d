# Snapshots written in the background (src/device/PngWriter.h, R/snapshot.R):
# the same bytes as a synchronous write, in place at every flush point, the
# atomic-file rules of src/device/AtomicFile.h kept, failures reported.

local_background <- function(env = parent.frame()) {
  withr::local_options(list(rglvtk.snapshot.background = TRUE), .local_envir = env)
}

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
    withr::local_options(list(rglvtk.snapshot.background = background))
    files <- file.path(dir, sprintf("%s-%02d.png", prefix, 1:8))
    for (k in seq_along(files)) {
      rgl.viewpoint(theta = 20 * k, phi = 15)
      rgl.snapshot(files[k])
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
  local_background()
  rgl.bg(color = "white")
  dir <- bg_dir()
  f <- file.path(dir, "white.png")
  rgl.snapshot(f)
  rgl.bg(color = "black")
  rgl.points(0, 0, 0)
  snapshotWait()
  img <- png::readPNG(f)
  expect_true(all(img == 1))
})

test_that("the file is in place after rgl.close(), the next snapshot, a texture read and snapshotWait()", {
  close_all()
  local_background()
  dir <- bg_dir()
  # rgl.close()
  rgl.open(width = 300, height = 200, offscreen = TRUE)
  turning_scene()
  f <- file.path(dir, "closed.png")
  rgl.snapshot(f)
  rgl.close()
  expect_false(rglvtk:::rglvtk_snapshot_pending())
  expect_identical(dim(png::readPNG(f)), c(200L, 300L, 3L))
  # the next snapshot: the earlier one is complete when it starts
  local_device(300, 200)
  turning_scene()
  a <- file.path(dir, "a.png")
  b <- file.path(dir, "b.png")
  rgl.snapshot(a)
  rgl.snapshot(b)
  expect_identical(dim(png::readPNG(a)), c(200L, 300L, 3L))
  # a texture read by rglvtk: the snapshot just taken is the texture
  rgl.snapshot(a)
  expect_silent(rgl.surface(1:2, 1:2, matrix(0, 2, 2), texture = a, color = "white"))
  # snapshotWait()
  expect_invisible(snapshotWait())
  expect_false(rglvtk:::rglvtk_snapshot_pending())
  expect_identical(dim(png::readPNG(b)), c(200L, 300L, 3L))
})

test_that("the atomic-file rules hold for background writes", {
  close_all()
  local_device(20, 20)
  local_background()
  dir <- bg_dir()
  # A replaced regular file keeps its mode.
  f <- file.path(dir, "private.png")
  writeLines("old", f)
  Sys.chmod(f, "0600", use_umask = FALSE)
  rgl.snapshot(f)
  snapshotWait()
  expect_true(is_png_file(f))
  expect_identical(format(file.info(f)$mode), "600")
  # A symbolic link is followed: the link stays, its target gets the PNG.
  target <- file.path(dir, "target.png")
  link <- file.path(dir, "link.png")
  writeLines("old", target)
  file.symlink(target, link)
  rgl.snapshot(link)
  snapshotWait()
  expect_identical(Sys.readlink(link), target)
  expect_true(is_png_file(target))
  # A hard-linked file is written in place, before rgl.snapshot() returns.
  h1 <- file.path(dir, "h1.png")
  h2 <- file.path(dir, "h2.png")
  writeLines("old", h1)
  file.link(h1, h2)
  rgl.snapshot(h1)
  expect_true(is_png_file(h2))
  # A character device is written into, never replaced.
  expect_silent(rgl.snapshot("/dev/null"))
  expect_true(file.info("/dev/null")$size == 0)
  # The longest legal basename works.
  long <- file.path(dir, paste0(strrep("x", 251), ".png"))
  rgl.snapshot(long)
  snapshotWait()
  expect_true(is_png_file(long))
  expect_setequal(list.files(dir, all.files = TRUE, no.. = TRUE),
                  c("private.png", "target.png", "link.png", "h1.png", "h2.png", basename(long)))
})

test_that("what is wrong with the target is still an error of rgl.snapshot() itself", {
  close_all()
  local_device(20, 20)
  local_background()
  missing_dir <- file.path(tempfile(), "sub", "x.png")
  expect_error(rgl.snapshot(missing_dir), "cannot write the snapshot.*No such file")
  expect_error(rgl.snapshot(tempdir()), "is a directory")
  expect_false(rglvtk:::rglvtk_snapshot_pending())
})

test_that("a background write that fails is an error naming the file at the next flush point", {
  # A file-size limit makes writes past 64 KiB fail (EFBIG) like a full disk.
  dir <- bg_dir()
  script <- tempfile(fileext = ".R")
  writeLines(c(
    "library(rglvtk); options(rglvtk.display = 'private', rglvtk.png.compression = 0)",
    "rgl.open(400, 400, offscreen = TRUE)",
    sprintf("dir <- '%s'", dir),
    "f <- function() {",
    "  first <- tryCatch(rgl.snapshot(file.path(dir, 'x.png')), error = conditionMessage)",
    "  wait <- tryCatch(snapshotWait(), error = conditionMessage)",
    "  again <- tryCatch(snapshotWait(), error = conditionMessage)",
    "  rgl.snapshot(file.path(dir, 'y.png'))",
    "  nxt <- tryCatch(rgl.snapshot(file.path(dir, 'z.png')), error = conditionMessage)",
    "  rgl.snapshot(file.path(dir, 'w.png'))",
    "  closing <- tryCatch(rgl.close(), warning = conditionMessage)",
    "  cat('first:', first, '\\n'); cat('wait:', wait, '\\n'); cat('again:', again, '\\n')",
    "  cat('next:', nxt, '\\n'); cat('close:', closing, '\\n')",
    "}",
    "f()",
    "cat('files:', length(list.files(dir, all.files = TRUE, no.. = TRUE)), '\\n')"
  ), script)
  out <- system(sprintf("sh -c \"trap '' XFSZ; ulimit -f 64; '%s' --vanilla '%s'\" 2>&1",
                        file.path(R.home("bin"), "Rscript"), script), intern = TRUE)
  out <- paste(out, collapse = "\n")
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
    sprintf("rgl.snapshot('%s')", f),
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
    "  rgl.snapshot(file.path(dir, 'parent.png'))",
    "  parallel::mclapply(1:2, function(i) tryCatch({",
    "    seen <- dim(png::readPNG(file.path(dir, 'parent.png')))",
    "    rgl.open(32, 32, offscreen = TRUE)",
    "    f <- file.path(dir, sprintf('child-%d.png', i))",
    "    rgl.snapshot(f)",
    "    own <- dim(png::readPNG(f))  # no flush point in between: written at once",
    "    rgl.quit()",
    "    paste(c(seen, own), collapse = 'x')",
    "  }, error = function(e) paste('child error:', conditionMessage(e))), mc.cores = 2)",
    "})",
    "cat(paste('child', unlist(out)), sep = '\\n')",
    "rgl.snapshot(file.path(dir, 'after.png')); snapshotWait()",
    "cat('after', paste(dim(png::readPNG(file.path(dir, 'after.png'))), collapse = 'x'), '\\n')"),
    timeout = 120)
  expect_identical(res$status, 0L, info = res$output)
  expect_identical(regmatches(res$output, gregexpr("child [^\n]*", res$output))[[1]],
                   rep("child 600x600x3x32x32x3", 2))
  expect_match(res$output, "after 600x600x3")
})

test_that("while knitr runs a document, and with the option off, the file is there when rgl.snapshot returns", {
  close_all()
  local_device(300, 300)
  turning_scene()
  dir <- bg_dir()
  withr::with_options(list(rglvtk.snapshot.background = TRUE, knitr.in.progress = TRUE), {
    f <- file.path(dir, "knitr.png")
    rgl.snapshot(f)
    expect_false(rglvtk:::rglvtk_snapshot_pending())
    expect_identical(dim(png::readPNG(f)), c(300L, 300L, 3L))
  })
  withr::with_options(list(rglvtk.snapshot.background = FALSE), {
    g <- file.path(dir, "sync.png")
    rgl.snapshot(g)
    expect_false(rglvtk:::rglvtk_snapshot_pending())
    expect_identical(dim(png::readPNG(g)), c(300L, 300L, 3L))
  })
  expect_error(withr::with_options(list(rglvtk.snapshot.background = NA), rgl.snapshot(g)),
               "rglvtk.snapshot.background")
})

test_that("snapshot3d() returns once its PNG is complete: its value can be read at once", {
  close_all()
  local_device(400, 300)
  local_background()
  turning_scene()
  expect_identical(dim(png::readPNG(snapshot3d())), c(300L, 400L, 3L))
  expect_false(rglvtk:::rglvtk_snapshot_pending())
})
