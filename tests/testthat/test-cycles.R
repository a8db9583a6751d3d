test_that("200 open/snapshot/close cycles in one session work", {
  close_all()
  f <- tempfile(fileext = ".png")
  ids <- integer(200)
  for (i in seq_len(200)) {
    ids[i] <- rgl.open(48, 32, offscreen = TRUE)
    rgl.snapshot(f)
    rgl.close()
  }
  expect_identical(anyDuplicated(ids), 0L)
  expect_identical(rgl.cur(), 0L)
  img <- png::readPNG(f) * 255
  expect_identical(dim(img), c(32L, 48L, 3L))
  expect_all_pixels(img, c(0, 0, 0), tol = 0)
})
