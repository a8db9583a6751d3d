# arc3d(): rgl 1.0.1's points (ref/rexports-rgl.rds, tools/rexports-rgl-values.R), drawing
# and argument checks.

test_that("arc3d() gives rgl's points", {
  for (case in c("arc_quarter", "arc_n", "arc_spiral", "arc_long", "arc_loops", "arc_two",
                 "arc_centre")) {
    expected <- rexports_rgl[[case]]
    actual <- switch(case,
      arc_quarter = arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), plot = FALSE),
      arc_n = arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), n = 4, plot = FALSE),
      arc_spiral = arc3d(c(1, 0, 0), c(0, 0, 2), c(0, 0, 0), plot = FALSE),
      arc_long = arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), base = 1, plot = FALSE),
      arc_loops = arc3d(c(1, 0, 0), c(0, 2, 0), c(0, 0, 0), base = -1, n = 3, plot = FALSE),
      arc_two = arc3d(rbind(c(1, 0, 0), c(0, 0, 1)), c(1, 1, 1) / sqrt(3), c(0, 0, 0),
                      plot = FALSE),
      arc_centre = arc3d(c(2, 1, 1), c(1, 2, 1), c(1, 1, 1), n = 5, plot = FALSE))
    expect_equal(actual, expected, ignore_attr = TRUE, tolerance = 1e-10, label = case)
  }
})

test_that("arc3d() keeps to the sphere, or spirals evenly in log radius", {
  q <- arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), plot = FALSE)
  expect_equal(nrow(q), ceiling(50 / 4) + 1)
  expect_equal(sqrt(rowSums(q^2)), rep(1, nrow(q)), tolerance = 1e-12)
  expect_equal(q[nrow(q), ], c(0, 1, 0))
  s <- arc3d(c(1, 0, 0), c(0, 4, 0), c(0, 0, 0), n = 8, plot = FALSE)
  expect_equal(diff(log(sqrt(rowSums(s^2)))), rep(log(4) / 8, 8), tolerance = 1e-12)
  r <- arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), n = 2, radius = 3, plot = FALSE)
  expect_equal(sqrt(rowSums(r^2)), rep(3, 3), tolerance = 1e-12)
  expect_warning(arc3d(c(1, 0, 0), c(-1, 0, 0), c(0, 0, 0), plot = FALSE), "opposite")
})

test_that("arc3d() draws one broken line of all the arcs", {
  dev <- local_device_tools()
  pts <- arc3d(rbind(c(1, 0, 0), c(0, 0, 1)), c(0, 1, 0), c(0, 0, 0), plot = FALSE)
  expect_equal(sum(is.na(pts[, 1])), 1L)
  id <- arc3d(rbind(c(1, 0, 0), c(0, 0, 1)), c(0, 1, 0), c(0, 0, 0), col = "red", lwd = 2)
  shapes <- rgl.scene()$shapes
  expect_equal(shapes$kind, "lines")
  expect_equal(shapes$primitives, nrow(pts) - 3L)   # segments of both strips, not the gap
  expect_equal(unique(material3d("color", id = id)), "#FF0000")
  before <- rgl.scene()$shapes
  expect_error(arc3d(1:2, c(0, 1, 0), 0), "'from' must be 3 numbers")
  expect_error(arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), n = 0), "'n' must be between 1")
  expect_error(arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), base = 0.5), "'base' must be whole")
  expect_error(arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), radius = -1), "'radius' must be")
  expect_error(arc3d(c(0, 0, 0), c(0, 1, 0), c(0, 0, 0)), "'from' of arc 1 is at its centre")
  expect_error(arc3d(c(1, 0, 0), c(0, 1, 0), c(0, 0, 0), col = "nocolour"), "'color'")
  expect_equal(rgl.scene()$shapes, before)
})
