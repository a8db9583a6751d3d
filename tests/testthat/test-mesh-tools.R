# as.triangles3d(), as.tmesh3d(), getBoundary3d(), clipMesh3d() and clipObj3d(), against
# what rgl 1.0.1 computed (ref/rexports-rgl.rds, tools/rexports-rgl-values.R).

test_that("as.triangles3d() lists a mesh's corners as rgl does", {
  expect_equal(as.triangles3d(cube3d()), rexports_rgl$tri_cube, ignore_attr = TRUE)
  expect_equal(dim(as.triangles3d(cube3d())), c(36L, 3L))
  expect_equal(as.triangles3d(cuboctahedron3d()), rexports_rgl$tri_cubo, ignore_attr = TRUE)
  expect_equal(as.triangles3d(addNormals(cube3d()), attribute = "normals"),
               rexports_rgl$tri_cube_normals, ignore_attr = TRUE, tolerance = 1e-12)
  cols <- cube3d(color = rainbow(8))
  expect_equal(as.triangles3d(cols, attribute = "colors"), rexports_rgl$tri_cube_colors,
               ignore_attr = TRUE)
  expect_null(as.triangles3d(cube3d(), attribute = "texcoords"))
  expect_null(as.triangles3d(mesh3d(vertices = diag(3), points = 1:3)))
  # Colours by face: each triangle of a quad takes the quad's colour.
  faces <- cube3d(color = rainbow(6), meshColor = "faces")
  rgb <- as.triangles3d(faces, attribute = "colors")
  expect_equal(rgb[1:3, 1:3], t(grDevices::col2rgb(rep(rainbow(6)[1], 3))), ignore_attr = TRUE)
  expect_equal(rgb[19:21, 1:3], t(grDevices::col2rgb(rep(rainbow(6)[1], 3))), ignore_attr = TRUE)
  expect_error(as.triangles3d(cube3d(), attribute = "size"), "'attribute' must be one of")
})

test_that("as.triangles3d() of ids reads back the drawn faces, surfaces cut as rgl cuts them", {
  dev <- local_device_tools()
  z <- matrix(c(0, 1, 2, 1, 3, 1, 0, 2, 0), 3, 3)
  id <- surface3d(1:3, 1:3, z)
  tri <- as.triangles3d(id)
  expect_equal(dim(tri), c(24L, 3L))
  # rgl's: the first triangle of each cell, (1,1), (2,1), (1,2) for the first, then
  # the second ones, (1,2), (2,1), (2,2) for the first cell.
  grid <- function(i, j) c(i, j, z[i, j])
  expect_equal(tri[1:3, ], rbind(grid(1, 1), grid(2, 1), grid(1, 2)))
  expect_equal(tri[4:6, ], rbind(grid(2, 1), grid(3, 1), grid(2, 2)))
  expect_equal(tri[13:15, ], rbind(grid(1, 2), grid(2, 1), grid(2, 2)))
  q <- quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 5, color = "red")
  tq <- as.triangles3d(q)
  expect_equal(tq[, 1:2], rbind(c(0, 0), c(1, 0), c(1, 1), c(0, 0), c(1, 1), c(0, 1)))
  expect_equal(unique(as.triangles3d(q, attribute = "colors")[, 1:4]), c(255, 0, 0, 1),
               ignore_attr = TRUE)
  p <- points3d(1:3, 1:3, 1:3)
  expect_null(as.triangles3d(p))          # no faces
  expect_equal(nrow(as.triangles3d(c(id, q, p))), 30L)
  expect_error(as.triangles3d(9999), "'obj' holds 9999, which is not a shape")
})

test_that("as.tmesh3d() splits quads after the triangles, as rgl", {
  m <- as.tmesh3d(cuboctahedron3d())
  expected <- rexports_rgl$tmesh_cubo
  expect_null(m$ib)
  expect_equal(unname(m$it), unname(expected$it))
  expect_equal(m$vb, expected$vb)
  # Per-face colours follow the quads' halves.
  cube <- cube3d(color = rainbow(6), meshColor = "faces")
  t <- as.tmesh3d(cube)
  expect_equal(t$material$color, rep(rainbow(6), each = 2))
  # Per-corner ("legacy") colours too.
  leg <- qmesh3d(c(0, 0, 0, 1, 1, 0, 0, 1, 1, 1, 0, 1, 0, 1, 0, 1), 1:4,
                 material = list(color = c("red", "green", "blue", "black")), meshColor = "legacy")
  expect_equal(as.tmesh3d(leg)$material$color, c("red", "green", "blue", "red", "blue", "black"))
  withseg <- mesh3d(vertices = diag(3), segments = 1:2, points = 3, triangles = 1:3)
  expect_false(is.null(as.tmesh3d(withseg)$is))
  dropped <- as.tmesh3d(withseg, drop = TRUE)
  expect_null(dropped$is)
  expect_null(dropped$ip)
  # The default method goes through as.mesh3d().
  d <- as.tmesh3d(rbind(c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0)), type = "quads")
  expect_equal(ncol(d$it), 2L)
  expect_error(as.tmesh3d(cube3d(), drop = NA), "'drop' must be TRUE or FALSE")
})

test_that("getBoundary3d() finds the unshared edges, sorted and simplified as rgl", {
  box <- cube3d(col = "blue")
  box$ib <- box$ib[, -(1:2)]
  b <- getBoundary3d(box)
  expect_equal(ncol(b$is), 6L)    # two neighbouring faces gone: one loop of 6
  expect_equal(ncol(b$is), ncol(rexports_rgl$boundary$is))
  full <- getBoundary3d(box, simplify = FALSE)
  expect_equal(full$vb, box$vb)
  # The same edges, each going the way its face goes, as rgl's.
  key <- function(is) sort(paste(is[1, ], is[2, ]))
  expect_equal(key(full$is), key(rexports_rgl$boundary_full$is))
  s <- getBoundary3d(box, sorted = TRUE, col = "black")
  expect_equal(s$material$color, "black")
  # Sorted: each segment starts where the one before ends, back to the start.
  expect_equal(s$is[1, -1], s$is[2, -6])
  expect_equal(s$is[2, 6], s$is[1, 1])
  sorted_rgl <- rexports_rgl$boundary_sorted
  coords <- function(m) round(t(m$vb[1:3, as.vector(m$is)]), 10)
  expect_equal(coords(s), coords(sorted_rgl))
  expect_equal(ncol(getBoundary3d(cube3d())$is), 0L)   # closed
  expect_error(getBoundary3d(box, sorted = "yes"), "'sorted' must be TRUE or FALSE")
  expect_error(getBoundary3d(box, col = "nocolour"), "'color' contains an unknown colour")
  expect_error(getBoundary3d(list()), "'mesh' must be a mesh3d object")
})

test_that("clipMesh3d() cuts the same triangles as rgl", {
  c1 <- clipMesh3d(cube3d(), fn = "z", bound = 0.25)
  expect_equal(triangle_set(c1), rexports_rgl$clip_z$tris)
  expect_equal(mesh_area(c1), rexports_rgl$clip_z$area)
  expect_equal(mesh_area(c1), 4 + 4 * 0.75 * 2, tolerance = 1e-12)  # top + 4 side strips
  expect_true(all(c1$vb[3, ] >= 0.25 - 1e-12))
  vecnorm <- function(vals) apply(vals, 1, function(row) sqrt(sum(row^2)))
  c2 <- clipMesh3d(cube3d(), fn = vecnorm, bound = sqrt(2), greater = FALSE, minVertices = 200)
  expect_equal(ncol(c2$it), rexports_rgl$clip_ball$n)
  expect_equal(mesh_area(c2), rexports_rgl$clip_ball$area, tolerance = 1e-10)
  expect_equal(proper(triangle_set(c2)), proper(rexports_rgl$clip_ball$tris))
  c3 <- clipMesh3d(icosahedron3d(), fn = function(x, y, z) x + 2 * y, bound = 0.3,
                   keepValues = TRUE)
  expect_equal(mesh_area(c3), rexports_rgl$clip_values$area, tolerance = 1e-12)
  expect_equal(sort(round(c3$values, 10)), rexports_rgl$clip_values$values)
  expect_true(all(c3$values >= 0.3 - 1e-12))
  # Values at the vertices, and NULL for the mesh's own values.
  ico <- icosahedron3d()
  v <- ico$vb[1, ]
  expect_equal(triangle_set(clipMesh3d(ico, fn = v)), triangle_set(clipMesh3d(ico, fn = "x")))
  ico$values <- v
  expect_equal(triangle_set(clipMesh3d(ico, fn = NULL)), triangle_set(clipMesh3d(ico, fn = "x")))
})

test_that("clipMesh3d() carries colours, normals and texture coordinates to the cut", {
  m <- addNormals(cube3d(color = c("red", "blue"), meshColor = "vertices"))
  m$material$color <- rep(c("#FF0000", "#0000FF"), 4)
  m$texcoords <- rbind(m$vb[1, ], m$vb[2, ])
  cut <- clipMesh3d(m, fn = "x", bound = 0.5)
  expect_equal(ncol(cut$normals), ncol(cut$vb))
  expect_equal(length(cut$material$color), ncol(cut$vb))
  on_cut <- abs(cut$vb[1, ] - 0.5) < 1e-12
  expect_true(any(on_cut))
  # Texture coordinates are interpolated as the positions are.
  expect_equal(cut$texcoords[1, ], cut$vb[1, ], tolerance = 1e-12)
  faces <- clipMesh3d(cube3d(color = rainbow(6), meshColor = "faces"), fn = "z", bound = 0)
  expect_identical(faces$meshColor, "faces")
  expect_equal(length(faces$material$color), ncol(faces$it))
  # Nothing kept, nothing cut.
  expect_null(clipMesh3d(cube3d(), fn = "z", bound = 5)$it)
  expect_equal(mesh_area(clipMesh3d(cube3d(), fn = "z", bound = -5)), 24)
})

test_that("clipMesh3d() names bad arguments", {
  expect_error(clipMesh3d(cube3d(), fn = 1:3), "'fn' must give one number per vertex \\(8\\)")
  expect_error(clipMesh3d(cube3d(), fn = c(1:7, NA)), "'fn' must not give NA")
  expect_error(clipMesh3d(cube3d(), fn = NULL), "'fn' can only be NULL")
  expect_error(clipMesh3d(cube3d(), fn = "no_such_function_here"), "'fn' names \"no_such")
  expect_error(clipMesh3d(cube3d(), fn = "z", bound = NA), "'bound' must be a single finite")
  expect_error(clipMesh3d(cube3d(), fn = "z", greater = 1), "'greater' must be TRUE or FALSE")
  expect_error(clipMesh3d(cube3d(), fn = "z", minVertices = -1), "'minVertices'")
  expect_error(clipMesh3d("cube", fn = "z"), "'mesh' must be a mesh3d object")
})

test_that("clipMesh3d(plot = TRUE) draws the cut mesh", {
  dev <- local_device_tools()
  ids <- clipMesh3d(cube3d(col = "red"), fn = "z", bound = 0, plot = TRUE)
  shapes <- rgl.scene()$shapes
  expect_true(all(ids %in% shapes$id))
  expect_equal(shapes$kind, "triangles")
  # The top, and per side 3: a half-quad keeps 2 corners (a quadrilateral, 2), one 1.
  expect_equal(shapes$primitives, 2 + 4 * 3)
})

test_that("clipObj3d() replaces shapes by their clipped copies", {
  dev <- local_device_tools()
  vecnorm <- function(vals) apply(vals, 1, function(row) sqrt(sum(row^2)))
  id1 <- shade3d(cube3d(col = "red"))
  id2 <- segments3d(c(-2, 2), c(0, 0), c(0, 0), color = "blue", lwd = 3)
  id3 <- points3d(c(0, 1.5), c(0, 0), c(0, 0))
  untouched <- clipObj3d(id1, fn = vecnorm, bound = sqrt(2))   # all corners are kept
  expect_equal(as.integer(untouched), as.integer(id1))
  new <- clipObj3d(c(id1, id2, id3), fn = vecnorm, bound = 1, greater = FALSE, minVertices = 200)
  shapes <- rgl.scene()$shapes
  expect_false(any(c(id1, id2, id3) %in% shapes$id))
  expect_true(all(new %in% shapes$id))
  seg <- rglvtk:::vtk_call(rglvtk:::rglvtk_shape_geometry, as.integer(new[2]))
  expect_equal(range(seg$positions[, 1]), c(-1, 1), tolerance = 1e-12)
  expect_equal(material3d("lwd", id = new[2]), 3)
  expect_equal(unique(material3d("color", id = new[2])), "#0000FF")
  expect_equal(shapes$vertices[shapes$id == new[3]], 1L)
  # Refused before anything changes.
  s <- spheres3d(0, 0, 0)
  before <- rgl.scene()$shapes
  expect_error(clipObj3d(c(new[1], s), fn = vecnorm, bound = 1), "'ids' holds .*\"spheres\"")
  expect_equal(rgl.scene()$shapes, before)
  expect_error(clipObj3d(new[1], fn = 3), "'fn' must be a function")
  expect_equal(rgl.scene()$shapes, before)
})
