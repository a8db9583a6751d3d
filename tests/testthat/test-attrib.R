# rgl.attrib(), rgl.attrib.count() and rgl.attrib.info(): a shape's attributes as rgl
# 1.0.1 reports them (the values below are rgl's own answers for the same calls).

local_attrib_device <- function(env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
}

test_that("rgl.attrib() reports vertices, colours, normals and centres as rgl does", {
  local_attrib_device()
  p <- points3d(1:4, 1:4, 1:4, col = c("red", "blue"))
  expect_equal(rgl.attrib(p, "vertices"),
               matrix(rep(1:4, 3), 4, dimnames = list(NULL, c("x", "y", "z"))))
  expect_equal(rgl.attrib(p, "colors"),
               matrix(c(1, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 1, 1, 1, 1), 4,
                      dimnames = list(NULL, c("r", "g", "b", "a"))))
  expect_equal(rgl.attrib.count(p, "normals"), 0L)
  q <- quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 0)
  expect_equal(unname(rgl.attrib(q, "normals")), matrix(rep(c(0, 0, 1), each = 4), 4))
  expect_equal(unname(rgl.attrib(q, "centers")), matrix(c(0.5, 0.5, 0), 1))
  expect_equal(unname(rgl.attrib(q, "colors")), matrix(c(0, 0, 0, 1), 1))
  # Prefixes, and first/last.
  expect_equal(rgl.attrib(p, "vert", first = 2, last = 3)[, "x"], c(2, 3))
})

test_that("rgl.attrib() reports surfaces, labels and spheres as rgl does", {
  local_attrib_device()
  s <- surface3d(1:2, 1:3, matrix(1:6, 2))
  expect_equal(rgl.attrib(s, "dim"), matrix(c(2, 3), 1, dimnames = list(NULL, c("r", "c"))))
  expect_equal(rgl.attrib.count(s, "vertices"), 6L)
  expect_equal(rgl.attrib.count(s, "texcoords"), 0L)
  # The plane z = x + 2 y (as rgl lays the grid): one normal, (-1, -2, 1) / sqrt(6).
  expect_equal(unname(rgl.attrib(s, "normals")[1, ]), c(-1, -2, 1) / sqrt(6), tolerance = 1e-6)
  t <- text3d(1, 2, 3, "hi", adj = c(0, 1), cex = 2)
  expect_equal(rgl.attrib(t, "texts"), matrix("hi", 1, dimnames = list(NULL, "text")))
  expect_equal(unname(rgl.attrib(t, "adj")), matrix(c(0, 1, 0.5), 1))
  expect_equal(unname(rgl.attrib(t, "cex")), matrix(2, 1))
  expect_equal(unname(rgl.attrib(t, "vertices")), matrix(c(1, 2, 3), 1))
  u <- text3d(0, 0, 0, "\u00e9t\u00e9")
  expect_identical(unname(rgl.attrib(u, "texts")[1, 1]), "\u00e9t\u00e9")
  sp <- spheres3d(1:2, 0, 0, radius = c(0.5, 1))
  expect_equal(unname(rgl.attrib(sp, "radii")), matrix(c(0.5, 1), 2))
  expect_equal(unname(rgl.attrib(sp, "centers")), matrix(c(1, 2, 0, 0, 0, 0), 2))
  info <- rgl.attrib.info(sp)
  expect_equal(info$attrib, c("vertices", "colors", "radii", "centers"))
  expect_equal(info$nrow, c(2L, 1L, 2L, 2L))
  expect_equal(info$ncol, c(3L, 4L, 1L, 3L))
  expect_equal(nrow(rgl.attrib.info(sp, showAll = TRUE)), 21L)
  expect_equal(nrow(rgl.attrib.info(c(s, t))), nrow(rgl.attrib.info(s)) + nrow(rgl.attrib.info(t)))
})

test_that("rgl.attrib() of an unknown id is empty, and bad arguments are named", {
  local_attrib_device()
  p <- points3d(1:3, 1:3, 1:3)
  expect_equal(dim(rgl.attrib(999, "vertices")), c(0L, 3L))
  expect_equal(rgl.attrib.count(999, "colors"), 0L)
  expect_error(rgl.attrib(p, "nonsense"), "'attrib'")
  expect_error(rgl.attrib(p, c("vertices", "colors")), "'attrib'")
  expect_error(rgl.attrib(p, "vertices", last = 9), "'last'")
  expect_error(rgl.attrib(p, "vertices", first = 0), "'first'")
  expect_error(rgl.attrib("p", "vertices"), "'id'")
  expect_error(rgl.attrib.info(p, showAll = NA), "'showAll'")
})
