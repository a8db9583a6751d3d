# projectDown() against rgl 1.0.1's matrices (printed by rgl in a separate process, to 12
# digits), and its checks.

test_that("projectDown() gives rgl 1.0.1's matrices", {
  rgl_values <- list(
    list(c(0, 0, 1), c(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)),
    list(c(1, 1, 1), c(0.816496580928, -0.408248290464, -0.408248290464, 0, 0,
                       0.707106781187, -0.707106781187, 0, 0.57735026919, 0.57735026919,
                       0.57735026919, 0, 0, 0, 0, 1)),
    list(c(1, 0, 0), c(0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1)),
    list(c(0, 2, 0, 2), c(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1)),
    list(c(-0.3, 0.5, 2), c(0.989577017119, 0.034926247663, 0.139704990652, 0, 0,
                            0.970142500145, -0.242535625036, 0, -0.144004608221,
                            0.240007680369, 0.960030721475, 0, 0, 0, 0, 1)))
  for (v in rgl_values) {
    P <- projectDown(v[[1]])
    expect_equal(dim(P), c(4L, 4L))
    expect_equal(as.vector(P), v[[2]], tolerance = 1e-10, info = deparse(v[[1]]))
  }
})

test_that("projectDown() looks down: up maps to the third coordinate, a rotation", {
  up <- c(2, -1, 0.5)
  P <- projectDown(up)
  expect_equal(asEuclidean(c(up, 1) %*% P), cbind(0, 0, sqrt(sum(up^2))))
  R <- P[1:3, 1:3]
  expect_equal(crossprod(R), diag(3))
  expect_equal(det(R), 1)
})

test_that("projectDown() checks 'up'", {
  expect_error(projectDown(1:2), "'up'")
  expect_error(projectDown(c(1, NA, 0)), "'up'")
  expect_error(projectDown("z"), "'up'")
  expect_error(projectDown(c(0, 0, 1, 0)), "'up'")
})
