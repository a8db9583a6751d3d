# The model's drawn geometry, without a window or VTK.

drawn <- function(kind, x, y = 0 * x, z = 0 * x, radius = 1, segments = 8, lit = TRUE) {
  rglvtk:::rglvtk_test_drawn_geometry(kind, as.numeric(x), as.numeric(y), as.numeric(z),
                                      radius, as.integer(segments), lit)
}

test_that("the model's sources include no VTK and no R", {
  files <- list.files(test_path("..", "..", "src", "model"), pattern = "\\.(h|cpp)$",
                      full.names = TRUE)
  skip_if(length(files) == 0, "the sources are not at hand")
  includes <- unlist(lapply(files, function(f) grep("#include", readLines(f), value = TRUE)))
  expect_false(any(grepl("<vtk|<R\\.h>|<Rcpp|Rinternals", includes)))
})

test_that("a quad draws as one quad, two triangles cut as rgl's, with its face normal at each corner", {
  g <- drawn("quads", c(0, 1, 1, 0), c(0, 0, 1, 1), c(0, 0, 0, 0))
  expect_identical(g$vertices.per, 4L)
  expect_equal(g$primitives, 1)
  expect_equal(nrow(g$positions), 4)
  # Lit per vertex (SPEC 5): the face's normal at every corner.
  expect_false(g$normals.per.face)
  expect_equal(g$normals, matrix(c(0, 0, 1), nrow = 4, ncol = 3, byrow = TRUE))
  # Along the corner 2-4 diagonal, corner 4 last in both, as rgl's OpenGL cuts.
  expect_identical(g$triangles, c(0L, 1L, 3L, 1L, 2L, 3L))
  # Turned the other way round, the normal follows.
  g <- drawn("triangles", c(0, 0, 1), c(0, 1, 0), c(0, 0, 0))
  expect_equal(g$normals, matrix(c(0, 0, -1), nrow = 3, ncol = 3, byrow = TRUE))
  # Unlit faces, points and lines carry no normals.
  expect_equal(nrow(drawn("quads", c(0, 1, 1, 0), c(0, 0, 1, 1), lit = FALSE)$normals), 0)
  expect_equal(nrow(drawn("lines", c(0, 1))$normals), 0)
  expect_length(drawn("points", 1:3)$triangles, 0)
})

test_that("a sphere of n segments has (n + 1) (n / 2 + 1) vertices on it", {
  for (n in c(8, 16)) {
    g <- drawn("spheres", 1, 2, 3, radius = 2, segments = n)
    rings <- n / 2
    expect_equal(nrow(g$positions), (n + 1) * (rings + 1))
    expect_equal(g$primitives, n * rings)
    # Every vertex at the radius, its normal pointing out of the centre.
    centred <- sweep(g$positions, 2, c(1, 2, 3))
    expect_equal(sqrt(rowSums(centred^2)), rep(2, nrow(centred)))
    expect_equal(g$normals, centred / 2, tolerance = 1e-6)
    # Quads, but at the poles only one triangle each.
    expect_equal(length(g$triangles) / 3, 2 * n * rings - 2 * n)
  }
})

test_that("a surface's normals are its grid's: a tilted plane has the plane's normal", {
  x <- c(0, 1, 2)
  z <- c(0, 1)
  heights <- outer(x, z, function(x, z) 0.5 * x)  # y = x / 2
  g <- drawn("surface", x, as.numeric(heights), z)
  expect_equal(nrow(g$positions), 6)
  expect_equal(g$primitives, 2)
  expect_length(g$indices, 8)
  n <- c(-0.5, 1, 0) / sqrt(1.25)
  expect_equal(g$normals, matrix(n, 6, 3, byrow = TRUE), tolerance = 1e-6)
  expect_length(g$triangles, 12)
})
