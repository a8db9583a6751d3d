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

test_that("rgl.attrib() of every attribute matches rgl 1.0.1's, but for the differences listed", {
  # tools/attrib-rgl-values.R ran helper-attrib-scenes.R's scene under rgl.
  ref <- readRDS(test_path("ref", "attrib-rgl.rds"))
  local_attrib_device()
  got <- attrib_values(attrib_scene())
  known <- c(
    # lines3d() keeps its strip as segments: a vertex per segment end.
    "lines/vertices", "lines/centers",
    # Texture coordinates are kept for textured faces only.
    "triangles/texcoords",
    # A wire mesh keeps its shared vertices, which rgl 1.0.1 expands to one
    # per face corner, and its faces come in another order. (A lit solid mesh
    # without normals takes a vertex per corner, as rgl's does.)
    "wire/vertices", "wire/normals", "wire/centers",
    # A surface's node normals average its quads' normals (rgl: its triangles').
    "surface/normals",
    # Labels keep a TrueType file, not R's family and font, and `pos` as adj.
    "texts/family", "texts/font", "texts_pos/family", "texts_pos/font", "texts_pos/pos",
    "texts_pos/adj",
    # rgl's are the polygon cut by the box, as its drawn triangles (with NaN rows).
    "planes/vertices", "planes/centers")
  for (shape in names(ref$values)) {
    for (a in attrib_names) {
      key <- paste(shape, a, sep = "/")
      # No shape keeps rgl's flags (ignoreExtent and the kinds' own) in this form.
      if (a == "flags" || key %in% known) next
      expect_equal(got[[shape]][[a]], ref$values[[shape]][[a]], tolerance = 0.01, label = key)
    }
  }
  # The list stays true: each of these still differs.
  for (key in known) {
    parts <- strsplit(key, "/", fixed = TRUE)[[1]]
    expect_false(isTRUE(all.equal(got[[parts[1]]][[parts[2]]], ref$values[[parts[1]]][[parts[2]]],
                                  tolerance = 0.01)), label = key)
  }
})
