# Each enum R names has one table in C++ (src/model/Names.h), read in both
# directions; an unknown name is an error naming the argument, also when a
# call reaches C++ past R's checks (the internal .Call functions).

tables <- list(
  FaceStyle = c("fill", "line", "point", "cull"),
  TexType = rglvtk:::texture_types,
  TexFilter = rglvtk:::texture_min_filters,
  StackType = c("shapes", "lights", "bbox"),
  ShapeKind = c("points", "lines", "triangles", "quads", "spheres", "surface", "texts",
                "sprites", "abclines", "planes", "clipplanes"),
  FogType = c("none", "linear", "exp", "exp2"),
  Transparency = c("peel", "fifo"),
  AntiAlias = c("none", "fxaa", "ssaa"),
  Spheres = c("imposter", "mesh"),
  VectorFormat = c("ps", "eps", "pdf", "tex", "svg"),
  Embedding = c("inherit", "modify", "replace"),
  ObjectType = c("shape", "light", "bboxdeco", "background", "subscene")
)

test_that("every name table round-trips and holds R's names", {
  for (t in names(tables)) {
    expect_identical(rglvtk:::rglvtk_test_name_table(t), tables[[t]], label = t)
    for (n in tables[[t]]) {
      expect_identical(rglvtk:::rglvtk_test_parse_name(t, n, "arg"), n)
    }
  }
})

test_that("an unknown name is an error that names the argument and the choices", {
  for (t in names(tables)) {
    expect_error(rglvtk:::rglvtk_test_parse_name(t, "nonesuch", "myarg"),
                 sprintf("unknown myarg 'nonesuch'; one of %s", paste(tables[[t]], collapse = ", ")),
                 fixed = TRUE, label = t)
    # Names are exact in C++: R's checks do the partial matching.
    expect_error(rglvtk:::rglvtk_test_parse_name(t, toupper(tables[[t]][1]), "myarg"),
                 "unknown myarg", label = t)
  }
})

test_that("the C++ entry points refuse unknown names instead of falling back", {
  local_device()
  m <- rglvtk:::material_from_dots()
  before <- rgl.scene()
  expect_error(rglvtk:::rglvtk_bg_set(FALSE, "fogg", m$color, m$alpha, m),
               "unknown fogtype 'fogg'; one of none, linear, exp, exp2", fixed = TRUE)
  q <- rgl.quality()
  expect_error(rglvtk:::rglvtk_quality_set(modifyList(q, list(transparency = "sorted"))),
               "unknown transparency 'sorted'", fixed = TRUE)
  expect_error(rglvtk:::rglvtk_quality_set(modifyList(q, list(antialias = "msaa"))),
               "unknown antialias 'msaa'; one of none, fxaa, ssaa", fixed = TRUE)
  expect_error(rglvtk:::rglvtk_quality_set(modifyList(q, list(spheres = "cubes"))),
               "unknown spheres 'cubes'", fixed = TRUE)
  expect_identical(rgl.quality(), q)
  expect_error(rglvtk:::rglvtk_pop("bboxdeco"), "unknown type 'bboxdeco'; one of shapes, lights, bbox",
               fixed = TRUE)
  expect_error(rglvtk:::rglvtk_clear("all"), "unknown type 'all'", fixed = TRUE)
  # Only the primitive kinds make a primitive shape.
  expect_error(rglvtk:::rglvtk_shape_add("spheres", 0, 0, 0, m$color, m$alpha, m),
               "unknown kind 'spheres'; one of points, lines, triangles, quads", fixed = TRUE)
  expect_error(rglvtk:::rglvtk_shape_add("points", 0, 0, 0, m$color, m$alpha,
                                         modifyList(m, list(front = "wire"))),
               "unknown front 'wire'; one of fill, line, point, cull", fixed = TRUE)
  expect_error(rglvtk:::rglvtk_shape_add("points", 0, 0, 0, m$color, m$alpha,
                                         modifyList(m, list(textype = "rgbx"))),
               "unknown textype 'rgbx'", fixed = TRUE)
  expect_error(rglvtk:::rglvtk_shape_add("points", 0, 0, 0, m$color, m$alpha,
                                         modifyList(m, list(texmagfilter = "cubic"))),
               "unknown texmagfilter 'cubic'", fixed = TRUE)
  expect_error(rglvtk:::rglvtk_postscript(tempfile(), "pgf", TRUE),
               "unknown fmt 'pgf'; one of ps, eps, pdf, tex, svg", fixed = TRUE)
  expect_identical(rgl.scene(), before)
})

test_that("R keeps classic RGL's stack names: bboxdeco and all", {
  local_device()
  rgl.points(0, 0, 0)
  rgl.bbox()
  rgl.pop("bboxdeco")
  expect_null(rgl.scene()$bbox)
  rgl.bbox()
  rgl.clear("all")
  s <- rgl.scene()
  expect_null(s$bbox)
  expect_identical(nrow(s$shapes), 0L)
  expect_identical(nrow(s$lights), 0L)
})
