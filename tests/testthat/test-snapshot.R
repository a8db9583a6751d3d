test_that("a snapshot is a PNG of the window's size showing the black background", {
  close_all()
  local_device(width = 97, height = 61)
  img <- snapshot_pixels("background")
  expect_identical(dim(img), c(61L, 97L, 3L))
  expect_all_pixels(img, c(0, 0, 0), tol = 0)
})

test_that("each device snapshots at its own size", {
  close_all()
  a <- local_device(40, 30)
  b <- local_device(25, 70)
  expect_identical(dim(snapshot_pixels()), c(70L, 25L, 3L))
  rgl.set(a)
  expect_identical(dim(snapshot_pixels()), c(30L, 40L, 3L))
})

test_that("rgl.snapshot returns the file name invisibly and overwrites a file", {
  close_all()
  local_device(20, 20)
  f <- tempfile(fileext = ".png")
  writeLines("not a png", f)
  expect_invisible(out <- rgl.snapshot(f))
  expect_identical(out, f)
  expect_identical(dim(png::readPNG(f)), c(20L, 20L, 3L))
})

test_that("format is matched case-insensitively and unknown formats are refused", {
  close_all()
  local_device(20, 20)
  f <- tempfile(fileext = ".png")
  expect_silent(rgl.snapshot(f, format = "PNG"))
  g <- tempfile(fileext = ".jpg")
  expect_error(rgl.snapshot(g, format = "jpeg"), "'format' must be one of \"png\"")
  expect_false(file.exists(g))
  # Classic RGL's names: rgl.snapshot(filename, fmt = "png", top = TRUE).
  expect_silent(rgl.snapshot(f, fmt = "png", top = FALSE))
  expect_silent(rgl.snapshot(f, "png"))
  expect_error(rgl.snapshot(g, fmt = "gif"), "'fmt' must be one of \"png\"")
  expect_error(rgl.snapshot(f, top = NA), "'top' must be TRUE or FALSE")
  expect_false(file.exists(g))
})

test_that("snapshot without a device opens one, as classic RGL did", {
  close_all()
  f <- tempfile(fileext = ".png")
  rgl.snapshot(f)
  expect_gt(rgl.cur(), 0L)
  expect_true(file.exists(f))
  close_all()
})

test_that("bad file names are clear errors and leave no file behind", {
  close_all()
  local_device(20, 20)
  expect_error(rgl.snapshot(NA_character_), "'filename' must be a single non-empty")
  expect_error(rgl.snapshot(""), "'filename'")
  expect_error(rgl.snapshot(c("a.png", "b.png")), "'filename'")
  expect_error(rgl.snapshot(42), "'filename'")
  missing_dir <- file.path(tempfile(), "sub", "x.png")
  expect_error(rgl.snapshot(missing_dir), "cannot write the snapshot.*No such file")
  expect_false(file.exists(missing_dir))
  expect_error(rgl.snapshot(tempdir()), "is a directory")
})

test_that("an unwritable location gives an error and no partial file", {
  close_all()
  local_device(20, 20)
  # /proc is never writable, not even for root.
  expect_error(rgl.snapshot("/proc/rglvtk-test.png"), "cannot write the snapshot")
  expect_false(file.exists("/proc/rglvtk-test.png"))
})

test_that("a disk that fills up mid-write gives an error and no partial file", {
  # A file-size limit makes writes past 64 KiB fail (EFBIG) like a full disk.
  dir <- tempfile()
  dir.create(dir)
  out <- run_r_with_file_limit(c(
    "library(rglvtk); options(rglvtk.display = 'private', rglvtk.png.compression = 0)",
    "rgl.open(400, 400, offscreen = TRUE)",
    sprintf("dir <- '%s'", dir),
    "r <- tryCatch(rgl.snapshot(file.path(dir, 'x.png')), error = conditionMessage)",
    "cat('result:', r, '\n')",
    "cat('files:', length(list.files(dir, all.files = TRUE, no.. = TRUE)), '\n')"
  ))
  expect_match(out, "result: writing the snapshot to .* failed")
  expect_match(out, "files: 0")
})

test_that("the compression level option changes the size, not the picture", {
  close_all()
  local_device(64, 64)
  f0 <- tempfile(fileext = ".png")
  f9 <- tempfile(fileext = ".png")
  withr::with_options(list(rglvtk.png.compression = 0), rgl.snapshot(f0))
  withr::with_options(list(rglvtk.png.compression = 9), rgl.snapshot(f9))
  expect_gt(file.size(f0), file.size(f9))
  expect_identical(png::readPNG(f0), png::readPNG(f9))
  expect_error(withr::with_options(list(rglvtk.png.compression = 12),
                                   rgl.snapshot(f0)), "rglvtk.png.compression")
})

test_that("a snapshot reuses the offscreen frame only while nothing changed", {
  # Snapshots of an unchanged offscreen scene read the frame already
  # rendered; every kind of change must still show in the next snapshot.
  close_all()
  local_device(48, 48)
  red <- c(255, 0, 0)
  rgl.bg(color = "black")
  rgl.quads(c(-1, 1, 1, -1), c(-1, -1, 1, 1), rep(0, 4), color = "red", lit = FALSE)
  first <- snapshot_pixels("reuse-first")
  expect_gt(share_of_colour(first, red), 0.2)
  expect_identical(snapshot_pixels("reuse-again"), first, ignore_attr = TRUE)

  # A refused call changes nothing, and the frame is still the same.
  expect_error(rgl.points(1, 2, "a"))
  expect_equal(snapshot_pixels("reuse-refused"), first, ignore_attr = TRUE)

  rgl.viewpoint(theta = 80, phi = 0)  # nearly edge-on: far less red
  turned <- snapshot_pixels("reuse-turned")
  expect_lt(share_of_colour(turned, red), share_of_colour(first, red) / 2)

  rglvtk:::rglvtk_render_now()  # a render of its own, then the snapshot reads it
  expect_equal(snapshot_pixels("reuse-rendered"), turned, ignore_attr = TRUE)

  rgl.bg(color = "blue")
  expect_gt(share_of_colour(snapshot_pixels("reuse-bg"), c(0, 0, 255)), 0.5)
  rgl.pop()
  expect_all_pixels(snapshot_pixels("reuse-popped"), c(0, 0, 255))
})

test_that("another device's renders leave a device's reused frame alone", {
  close_all()
  a <- local_device(32, 32)
  rgl.bg(color = "red")
  expect_all_pixels(snapshot_pixels("frame-a"), c(255, 0, 0))
  local_device(32, 32)
  rgl.bg(color = "green")
  expect_all_pixels(snapshot_pixels("frame-b"), c(0, 255, 0))
  rgl.set(a)
  expect_all_pixels(snapshot_pixels("frame-a-again"), c(255, 0, 0))
})

test_that("a quality change and a supersampled snapshot show in the next snapshot", {
  close_all()
  local_device(40, 40)
  rgl.bg(color = "black")
  rgl.spheres(0, 0, 0, radius = 1, color = "white", lit = FALSE)
  plain <- snapshot_pixels("quality-plain")
  rgl.quality(antialias = "ssaa", ssaa = 2)
  smooth <- snapshot_pixels("quality-ssaa")
  expect_false(isTRUE(all.equal(plain, smooth, check.attributes = FALSE)))
  rgl.quality(antialias = "none")
  # After the large supersampled frame, the plain one is rendered again.
  expect_equal(snapshot_pixels("quality-plain-again"), plain, ignore_attr = TRUE)
})
