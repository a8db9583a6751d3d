test_that("a session starts with no current device", {
  close_all()
  expect_identical(rgl.cur(), 0L)
})

test_that("rgl.open returns a new id invisibly and makes it current", {
  close_all()
  expect_invisible(a <- rgl.open(64, 64, offscreen = TRUE))
  expect_true(is.integer(a) && a > 0)
  expect_identical(rgl.cur(), a)
  b <- rgl.open(64, 64, offscreen = TRUE)
  expect_gt(b, a)
  expect_identical(rgl.cur(), b)
  close_all()
})

test_that("ids are never reused, even after closing and rgl.quit", {
  close_all()
  a <- rgl.open(32, 32, offscreen = TRUE)
  rgl.close()
  b <- rgl.open(32, 32, offscreen = TRUE)
  expect_gt(b, a)
  rgl.quit()
  c <- rgl.open(32, 32, offscreen = TRUE)
  expect_gt(c, b)
  close_all()
})

test_that("rgl.set switches the current device and returns the previous one", {
  close_all()
  a <- rgl.open(32, 32, offscreen = TRUE)
  b <- rgl.open(32, 32, offscreen = TRUE)
  expect_invisible(previous <- rgl.set(a))
  expect_identical(previous, b)
  expect_identical(rgl.cur(), a)
  expect_error(rgl.set(b + 100), "not an open device")
  expect_identical(rgl.cur(), a)  # unchanged by the failed call
  close_all()
})

test_that("rgl.close closes the current device; the newest remaining becomes current", {
  close_all()
  a <- rgl.open(32, 32, offscreen = TRUE)
  b <- rgl.open(32, 32, offscreen = TRUE)
  c <- rgl.open(32, 32, offscreen = TRUE)
  rgl.set(a)
  expect_identical(rgl.close(), c)
  expect_identical(rglvtk:::rglvtk_device_ids(), c(b, c))
  expect_identical(rgl.cur(), c)
  rgl.close()
  expect_identical(rgl.cur(), b)
  rgl.close()
  expect_identical(rgl.cur(), 0L)
  expect_error(rgl.close(), "no device is open")
})

test_that("rgl.quit closes all devices and stops the private X server", {
  close_all()
  rgl.open(32, 32, offscreen = TRUE)
  rgl.open(32, 32, offscreen = TRUE)
  info <- rglvtk:::rglvtk_display_info()
  expect_true(info$private)
  expect_true(process_exists(info$pid))
  expect_invisible(rgl.quit())
  expect_identical(rgl.cur(), 0L)
  expect_false(rglvtk:::rglvtk_display_info()$connected)
  expect_false(process_exists(info$pid))
  expect_silent(rgl.quit())  # twice is harmless
})

test_that("bad rgl.open arguments are clear errors that open nothing", {
  close_all()
  expect_error(rgl.open(width = -1), "'width' must be between 1 and 8192")
  expect_error(rgl.open(width = 0), "'width'")
  expect_error(rgl.open(width = 1e6), "'width'")
  expect_error(rgl.open(height = NA), "'height' must be a single whole number")
  expect_error(rgl.open(height = 10.5), "'height' must be a single whole number")
  expect_error(rgl.open(width = "100"), "'width' must be a single whole number")
  expect_error(rgl.open(width = c(1, 2)), "'width' must be a single whole number")
  expect_error(rgl.open(width = Inf), "'width'")
  expect_error(rgl.open(offscreen = "yes"), "'offscreen' must be TRUE, FALSE or NA")
  expect_error(rgl.open(offscreen = c(TRUE, FALSE)), "'offscreen'")
  expect_error(rgl.set("a"), "'which' must be a single whole number")
  expect_error(rgl.set(0), "'which'")
  expect_error(rgl.set(1, silent = NA), "'silent' must be TRUE or FALSE")
  expect_identical(rgl.cur(), 0L)
})

test_that("a window closed by the window manager closes its device cleanly", {
  close_all()
  user <- local_user_display()
  res <- run_r(c(
    "id <- rgl.open(120, 90, offscreen = FALSE)",
    "info <- rglvtk:::rglvtk_device_info()",
    "cat('offscreen', info$offscreen, '\\n')",
    "cat('private', rglvtk:::rglvtk_display_info()$private, '\\n')",
    "f <- tempfile(fileext = '.png'); rgl.snapshot(f)",
    "cat('dim', dim(png::readPNG(f)), '\\n')",
    "rglvtk:::rglvtk_test_send_close(id)",
    "deadline <- Sys.time() + 5",
    "while (rgl.cur() != 0 && Sys.time() < deadline) Sys.sleep(0.05)",
    "cat('cur', rgl.cur(), '\\n')",
    "id2 <- rgl.open(50, 50, offscreen = FALSE)",
    "cat('reopened', id2, '\\n')"
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "offscreen FALSE")
  expect_match(res$output, "private FALSE")
  expect_match(res$output, "dim 90 120 3")
  expect_match(res$output, "cur 0")
  expect_match(res$output, "reopened 2")
})

test_that("a shown window that is resized renders and snapshots at its new size", {
  skip_if_not(nzchar(Sys.which("xdotool")), "xdotool is not installed")
  user <- local_user_display()
  f <- tempfile(fileext = ".png")
  res <- run_r(c(
    "rgl.open(120, 90, offscreen = FALSE)",
    "rgl.points(0, 0, 0, color = 'red', size = 5, lit = FALSE)",
    "win <- format(rglvtk:::rglvtk_device_info()$window, scientific = FALSE)",
    "system(sprintf('xdotool windowsize %s 200 150', win))",
    "for (i in 1:20) Sys.sleep(0.05)",
    "d <- rgl.scene()$device",
    "cat('size', d$width, d$height, '\\n')",
    sprintf("rgl.snapshot('%s')", f)
  ), env = paste0("DISPLAY=", user$display))
  expect_identical(res$status, 0L, info = res$output)
  expect_match(res$output, "size 200 150")
  img <- png::readPNG(f) * 255
  expect_identical(dim(img), c(150L, 200L, 3L))
  # The point is drawn at the centre of the new window.
  expect_equal(unname(centre_of(img, c(255, 0, 0))), c(100.5, 75.5), tolerance = 0.03)
})
