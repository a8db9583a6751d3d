# pch3d(): the shapes it draws for symbols and characters, their colours on screen,
# and its argument checks.

test_that("pch3d() draws one sprite shape per symbol, colour and fill, and one text", {
  dev <- local_device_tools()
  ids <- pch3d(1:5, rep(0, 5), rep(0, 5), pch = c(16, 21, 65, 16, 21), color = "red",
               bg = c("blue", "blue", "white", "white", "green"))
  shapes <- rgl.scene()$shapes
  expect_equal(sort(as.integer(ids)), sort(shapes$id))
  # 16 twice (bg does not matter for it), 21 with two fills, and the "A".
  expect_equal(sum(shapes$kind == "sprites"), 3L)
  expect_equal(sum(shapes$kind == "texts"), 1L)
  expect_equal(shapes$vertices[shapes$kind == "texts"], 1L)
  expect_equal(sort(shapes$primitives[shapes$kind == "sprites"]), c(1L, 1L, 2L))
})

test_that("pch3d() symbols face the viewer in their colours, 21-25 filled with bg", {
  dev <- local_device_tools()
  pch3d(0, 0, 0, pch = 15, color = "red", radius = 0.5)
  view3d(0, 0, zoom = 1)
  img <- snapshot_pixels("pch3d-square")
  expect_equal(as.vector(img[64, 64, 1:3]), c(255, 0, 0))
  red <- share_of_colour(img, c(255, 0, 0))
  clear3d()
  pch3d(0, 0, 0, pch = 22, color = "red", bg = "blue", radius = 0.5)
  img2 <- snapshot_pixels("pch3d-outline")
  expect_equal(as.vector(img2[64, 64, 1:3]), c(0, 0, 255))
  # The same square, filled blue, outlined red.
  expect_gt(share_of_colour(img2, c(0, 0, 255)), 0.8 * red)
  expect_gt(share_of_colour(img2, c(255, 0, 0)), 0)
  clear3d()
  pch3d(0, 0, 0, pch = 1, color = "blue", radius = 0.5)   # an open circle
  img3 <- snapshot_pixels("pch3d-circle")
  expect_equal(as.vector(img3[64, 64, 1:3]), c(255, 255, 255))
  expect_gt(share_of_colour(img3, c(0, 0, 255), tol = 60), 0)
})

test_that("pch3d() sizes symbols by the data's range and cex, or radius", {
  dev <- local_device_tools()
  x <- c(-4, 4)
  draw <- function(...) {
    clear3d()
    pch3d(x, c(0, 0), c(0, 0), pch = 15, color = "red", ...)
    view3d(0, 0, zoom = 1)
    share_of_colour(snapshot_pixels("pch3d-size"), c(255, 0, 0))
  }
  # rgl's size: cex / 8 of the root mean square range, 8 / sqrt(3).
  auto <- draw()
  expect_gt(auto, 0)
  expect_equal(draw(radius = 8 / sqrt(3) / 8), auto)
  expect_equal(draw(cex = 2), draw(radius = 2 * 8 / sqrt(3) / 8))
  expect_gt(draw(cex = 2), 3 * auto)
})

test_that("pch3d() checks its arguments before it draws", {
  dev <- local_device_tools()
  points3d(0, 0, 0)
  before <- rgl.scene()$shapes
  expect_error(pch3d(0, 0, 0, pch = 30), "'pch' must be numbers from 0 to 25 or 32 to 255")
  expect_error(pch3d(0, 0, 0, pch = NA), "'pch' must be symbol numbers or characters")
  expect_error(pch3d(0, 0, 0, color = "nocolour"), "'color' contains an unknown colour")
  expect_error(pch3d(0, 0, 0, bg = "nocolour"), "'bg' contains an unknown colour")
  expect_error(pch3d(0, 0, 0, cex = -1), "'cex' must be between 0")
  expect_error(pch3d(0, 0, 0, radius = NA), "'radius' must be a single finite number")
  expect_error(pch3d(0, 0, 0, lit = "no"), "'lit' must be TRUE or FALSE")
  expect_error(pch3d(0, 0, 0, shininess = "x"), "shininess")
  expect_equal(rgl.scene()$shapes, before)
})
