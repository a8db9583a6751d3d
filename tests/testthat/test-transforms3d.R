# Transformation matrices and transforms of points and meshes, against rgl 1.0.1's values
# (ref/mesh3d-rgl.rds, tools/mesh3d-rgl-values.R).

rgl_values <- readRDS(test_path("ref", "mesh3d-rgl.rds"))

unit_columns <- function(n) n[1:3, , drop = FALSE] / rep(sqrt(colSums(n[1:3, , drop = FALSE]^2)), each = 3)

test_that("the matrices are rgl's", {
  expect_equal(identityMatrix(), diag(4))
  expect_equal(rotationMatrix(pi / 3, 1, 2, 3), rgl_values$rot)
  expect_equal(rotationMatrix(matrix = diag(3) * 2), rgl_values$rot_m)
  expect_equal(rotationMatrix(0, 1, 0, 0), diag(4))
  expect_equal(scaleMatrix(1, 2, 3), rgl_values$scaleM)
  expect_equal(translationMatrix(1, 2, 3), rgl_values$transM)
  m <- matrix(1:16, 4)
  expect_equal(rotationMatrix(matrix = m), m)
})

test_that("points and rows of points transform as in rgl", {
  expect_equal(translate3d(matrix(1:6, 2, 3), 1, 2, 3), rgl_values$translate_mat)
  expect_equal(rotate3d(matrix(1:6, 2, 3), pi / 2, 0, 0, 1), rgl_values$rotate_mat)
  expect_equal(transform3d(matrix(1:6, 2, 3), scaleMatrix(2, 3, 4)), rgl_values$transform_mat)
  expect_equal(rotate3d(c(2, 0, 0), pi / 4, 0, 1, 0), matrix(c(sqrt(2), 0, sqrt(2)), 1))
  expect_equal(scale3d(c(1, 1, 1, 1), 2, 3, 4), matrix(c(2, 3, 4, 1), 1))
  expect_equal(asHomogeneous(matrix(1:6, 2, 3)), rgl_values$asHom)
  expect_equal(asEuclidean(matrix(c(2, 4, 6, 2, 3, 6, 9, 3), 2, 4, byrow = TRUE)), rgl_values$asEuc)
  expect_equal(asHomogeneous2(matrix(1:6, 3, 2)), rgl_values$asHom2)
  expect_equal(asEuclidean2(matrix(c(2, 4, 6, 2, 3, 6, 9, 3), 4, 2)), rgl_values$asEuc2)
  expect_equal(asHomogeneous(1:3), matrix(c(1, 2, 3, 1), 1))
})

test_that("meshes transform with their normals", {
  expect_equal(rotate3d(cube3d(), pi / 4, 1, 1, 0)$vb, rgl_values$rotate_cube$vb)
  r <- rotate3d(addNormals(cube3d()), pi / 4, 1, 1, 0)
  expect_equal(unit_columns(r$normals), unit_columns(rgl_values$rotate_norm$normals))
  s <- scale3d(addNormals(octahedron3d()), 1, 2, 3)
  expect_equal(s$vb, rgl_values$scale_norm$vb)
  expect_equal(unit_columns(s$normals), unit_columns(rgl_values$scale_norm$normals))
  expect_equal(s$normals[4, ], rep(1, 6))
  t <- translate3d(addNormals(cube3d()), 1, 2, 3)
  expect_equal(t$normals, addNormals(cube3d())$normals)
  expect_equal(t$vb[1:3, 1], c(0, 1, 2))
  # Under a shear the normals stay perpendicular to the face.
  tri <- tmesh3d(c(0, 0, 0, 1, 0, 0, 0, 1, 1), 1:3, homogeneous = FALSE,
                 normals = rbind(c(0, -1, 1), c(0, -1, 1), c(0, -1, 1)))
  shear <- diag(4)
  shear[2, 1] <- 1
  m <- transform3d(tri, shear)
  v <- m$vb[1:3, ]
  n <- m$normals[1:3, 1]
  expect_equal(sum(n * (v[, 2] - v[, 1])), 0)
  expect_equal(sum(n * (v[, 3] - v[, 1])), 0)
  expect_equal(sqrt(sum(n^2)), 1)
})

test_that("transforms name the argument they reject", {
  expect_error(rotationMatrix("a", 1, 0, 0), "'angle'")
  expect_error(rotationMatrix(1, 0, 0, 0), "'x'")
  expect_error(rotationMatrix(matrix = diag(2)), "'matrix'")
  expect_error(scaleMatrix(1, NA, 1), "'y'")
  expect_error(translationMatrix(1, 2, "z"), "'z'")
  expect_error(translate3d(1:5, 1, 1, 1), "'obj'")
  expect_error(asEuclidean(1:5), "'x'")
  expect_error(asHomogeneous2("a"), "'x'")
  expect_error(transform3d(cube3d(), diag(5)), "'matrix'")
})
