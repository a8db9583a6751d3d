# Inputs that used to block R or poison later renders are refused with an error
# that names the argument.

test_that("a FIFO or a directory as a texture is an error, never a blocked R", {
  skip_if_not(nzchar(Sys.which("mkfifo")), "mkfifo is not installed")
  res <- run_r(c(
    "options(rglvtk.display = 'private')",
    "fifo <- tempfile(); system2('mkfifo', fifo)",
    "rgl.open(32, 32, offscreen = TRUE)",
    "for (t in c(fifo, tempdir())) {",
    "  r <- tryCatch(rgl.spheres(0, 0, 0, texture = t), error = conditionMessage)",
    "  cat('result:', r, '\\n')",
    "}",
    "cat('shapes', nrow(rgl.ids()), '\\n')"
  ), timeout = 60)
  expect_identical(res$status, 0L, info = res$output)
  # Checked at the call (R/checks.R's check_texture()), saying which kind it is.
  expect_match(res$output, "'texture' must name a regular file \\(a PNG\\), but .* is a FIFO")
  expect_match(res$output, "'texture' must name a regular file \\(a PNG\\), but .* is a directory")
  expect_identical(lengths(regmatches(res$output, gregexpr("regular file", res$output))), 2L)
  expect_match(res$output, "shapes 0")
})

test_that("a label with invalid UTF-8 is an error naming text", {
  close_all()
  local_device(32, 32)
  bad <- "ok\xff\xfe"
  Encoding(bad) <- "UTF-8"
  expect_error(rgl.texts(0, 0, 0, c("fine", bad)), "'text' holds invalid UTF-8 \\(label 2\\)")
  expect_equal(nrow(rgl.ids()), 0)
  expect_silent(rgl.texts(0, 0, 0, "fine"))
})

test_that("extreme adj values and ids are handled, not undefined", {
  close_all()
  local_device(32, 32)
  expect_silent(rgl.texts(0, 0, 0, "far", adj = c(1e300, -1e300)))
  expect_silent(rgl.snapshot(tempfile(fileext = ".png")))
  expect_error(rgl.pop(id = 1e10), "'id' must be whole numbers >= 0")
  expect_error(rgl.pop(id = -1), "'id'")
  expect_equal(nrow(rgl.ids()), 1)
})
