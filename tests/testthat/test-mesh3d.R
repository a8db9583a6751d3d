# Mesh objects (structure against values rgl 1.0.1 computed, stored in
# ref/mesh3d-rgl.rds by tools/mesh3d-rgl-values.R) and their drawing over shared vertices.

rgl_values <- readRDS(test_path("ref", "mesh3d-rgl.rds"))

expect_mesh_like_rgl <- function(mesh, name, parts = c("vb", "it", "ib", "normals")) {
  expected <- rgl_values[[name]]
  expect_s3_class(mesh, "mesh3d")
  for (part in parts) {
    if (is.null(expected[[part]])) {
      expect_null(mesh[[part]], label = paste(name, part))
    } else {
      expect_equal(unname(mesh[[part]]), unname(expected[[part]]), label = paste(name, part),
                   ignore_attr = TRUE, tolerance = 1e-12)
    }
  }
}

local_device3d <- function(env = parent.frame()) {
  id <- open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  withr::defer(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id), envir = env)
  id
}

test_that("the solids have rgl's vertices and faces", {
  for (f in c("cube3d", "tetrahedron3d", "octahedron3d", "icosahedron3d", "dodecahedron3d",
              "cuboctahedron3d", "oh3d")) {
    m <- get(f)()
    expect_equal(class(m), c("mesh3d", "shape3d"))
    expect_mesh_like_rgl(m, f, c("vb", "it", "ib"))
    expect_equal(m$meshColor, "vertices")
  }
  expect_equal(cube3d(col = "red", alpha = 0.5)$material, list(color = "red", alpha = 0.5))
  expect_equal(cube3d(trans = scaleMatrix(2, 3, 4))$vb[1:3, 8], c(2, 3, 4))
})

test_that("mesh3d(), tmesh3d() and qmesh3d() build rgl's lists", {
  expect_mesh_like_rgl(tmesh3d(c(0, 1, 0, 1, 0, 0, 0, 0, 1), c(1, 2, 3), homogeneous = FALSE),
                       "tmesh")
  expect_mesh_like_rgl(qmesh3d(c(0, 0, 0, 1, 1, 0, 0, 1, 1, 1, 0, 1, 0, 1, 0, 1), 1:4), "qmesh")
  m <- mesh3d(x = c(0, 1, 0, 1), y = c(0, 0, 1, 1), z = 0, triangles = c(1, 2, 3, 2, 4, 3))
  expect_mesh_like_rgl(m, "mesh3d_xyz")
  m <- mesh3d(vertices = matrix(1:9, 3), points = 1:3, segments = c(1, 2, 2, 3),
              normals = c(0, 0, 1), texcoords = cbind(1:3, 3:1), meshColor = "face")
  expect_equal(m$ip, matrix(1:3, 1))
  expect_equal(dim(m$is), c(2L, 2L))
  expect_equal(m$normals, matrix(c(0, 0, 1), 3, 3))
  expect_equal(m$texcoords, rbind(1:3, 3:1))
  expect_equal(m$meshColor, "faces")
  expect_output(print(cuboctahedron3d()), "mesh3d object with 12 vertices, 8 triangles, 6 quads")
})

test_that("mesh constructors name the argument they reject", {
  expect_error(mesh3d(vertices = matrix(1:10, 5)), "'vertices'")
  expect_error(mesh3d(vertices = matrix(1:9, 3), triangles = c(1, 2, 4)), "'triangles'.*1 to 3")
  expect_error(mesh3d(vertices = matrix(1:9, 3), quads = 1:3), "'quads'")
  expect_error(mesh3d(1:3, 1:3, 1:3, meshColor = "corners"), "'meshColor'")
  expect_error(mesh3d(1:3, 1:3, 1:3, material = "red"), "'material'")
  expect_error(tmesh3d(1:7, 1:3, homogeneous = FALSE), "'vertices'")
  expect_error(subdivision3d(cube3d(), depth = -1), "'depth'")
  expect_error(addNormals(cube3d(), angleWeighted = "yes"), "'angleWeighted'")
  expect_error(mergeVertices(list(vb = 1)), "'mesh'")
  expect_error(mergeVertices(cube3d(), attribute = "size"), "'attribute'")
  expect_error(cube3d(trans = diag(2)), "'trans'")
})

test_that("as.mesh3d(), mergeVertices(), addNormals() and subdivision3d() agree with rgl", {
  xyz <- rbind(c(0, 0, 0), c(1, 0, 0), c(0, 1, 0), c(1, 0, 0), c(0, 1, 0), c(1, 1, 0))
  expect_mesh_like_rgl(as.mesh3d(xyz), "asmesh_tri", c("vb", "it"))
  expect_mesh_like_rgl(mergeVertices(as.mesh3d(xyz, merge = FALSE)), "merge", c("vb", "it"))
  expect_equal(ncol(as.mesh3d(xyz, merge = FALSE)$vb), 6L)
  expect_error(as.mesh3d(xyz, type = "quads"), "'x' has 6 vertices")
  expect_equal(ncol(as.mesh3d(xyz, type = c("quads", "triangles"), merge = FALSE)$it), 2L)
  expect_true(is.null(as.mesh3d(xyz, type = "segments")$it))
  expect_identical(as.mesh3d(cube3d()), cube3d())
  expect_mesh_like_rgl(addNormals(cube3d()), "addNormals_cube")
  expect_mesh_like_rgl(addNormals(icosahedron3d()), "addNormals_ico")
  expect_mesh_like_rgl(subdivision3d(cube3d()), "subdiv_cube", c("vb", "ib"))
  expect_mesh_like_rgl(subdivision3d(tetrahedron3d(), depth = 2), "subdiv_tet2", c("vb", "it"))
  expect_mesh_like_rgl(subdivision3d(cube3d(), deform = FALSE, normalize = TRUE),
                       "subdiv_cube_nodeform", c("vb", "ib"))
  # Vertices with differing normals stay apart when normals are compared.
  m <- as.mesh3d(xyz, merge = FALSE)
  m$normals <- rbind(0, 0, c(1, 1, 1, -1, -1, 1))
  expect_equal(ncol(mergeVertices(m, attribute = c("vertices", "normals"))$vb), 6L)
  expect_equal(ncol(mergeVertices(m)$vb), 4L)
  # Normals that only repeat the faces' are dropped, as in rgl.
  m$normals <- rbind(0, 0, c(1, 1, 1, -1, -1, -1))
  expect_null(mergeVertices(m, attribute = c("vertices", "normals"))$normals)
  expect_error(mergeVertices(m, notEqual = matrix(TRUE, 2, 2)), "'notEqual'")
  apart <- matrix(FALSE, 6, 6)
  apart[2, 4] <- TRUE
  expect_equal(ncol(mergeVertices(as.mesh3d(xyz, merge = FALSE), notEqual = apart)$vb), 5L)
})

test_that("shade3d() draws a mesh over its shared vertices where the lighting allows, per kind of face", {
  local_device3d()
  # Unlit, or lit with normals of its own: the shared vertices.
  ids <- shade3d(cube3d(col = "red"), lit = FALSE)
  expect_named(ids, "quads")
  s <- rgl.scene()$shapes
  expect_equal(s$kind, "quads")
  expect_equal(s$vertices, 8)
  expect_equal(s$primitives, 6)
  clear3d()
  shade3d(addNormals(cube3d(col = "red")))
  expect_equal(rgl.scene()$shapes$vertices, 8)
  clear3d()
  # Lit without normals: each face lit with its own normal at its corners, a
  # vertex per corner, as rgl 1.0.1 draws it (SPEC 5's per-vertex lighting).
  shade3d(cube3d(col = "red"))
  expect_equal(rgl.scene()$shapes$vertices, 24)
  clear3d()
  ids <- shade3d(cuboctahedron3d(), lit = FALSE)
  expect_named(ids, c("triangles", "quads"))
  s <- rgl.scene()$shapes
  expect_equal(s$vertices, c(12, 12))
  expect_equal(s$primitives, c(8, 6))
  clear3d()
  # Unlit colours that differ per face need a vertex per corner; per vertex
  # they do not.
  shade3d(cube3d(), col = rainbow(6), meshColor = "faces", lit = FALSE)
  shade3d(cube3d(), col = rainbow(8), meshColor = "vertices", lit = FALSE)
  shade3d(cube3d(), col = rainbow(3), meshColor = "legacy", lit = FALSE)
  shade3d(cube3d(), col = "red", meshColor = "faces", lit = FALSE)
  expect_equal(rgl.scene()$shapes$vertices, c(24, 8, 24, 8))
  clear3d()
  # A vertex that cannot be drawn drops only the faces using it.
  m <- cube3d()
  m$vb[1, 1] <- NA
  shade3d(m)
  expect_equal(rgl.scene()$shapes$primitives, 3)
  expect_equal(rgl.scene()$shapes$dropped, 3)
})

test_that("wire3d(), dot3d(), points and segments, meshColor = \"edges\"", {
  local_device3d()
  wire3d(cube3d())
  dot3d(cube3d())
  m <- mesh3d(vertices = matrix(c(0, 0, 0, 1, 0, 0, 1, 1, 0), 3), points = 1:3,
              segments = c(1, 2, 2, 3))
  ids <- shade3d(m, col = c("red", "green", "blue"))
  expect_named(ids, c("points", "segments"))
  ids <- wire3d(icosahedron3d(), col = rainbow(30), meshColor = "edges")
  s <- rgl.scene()$shapes
  expect_equal(s$kind, c("quads", "quads", "points", "lines", "lines"))
  expect_equal(s$primitives[5], 60)
  expect_error(shade3d(icosahedron3d(), meshColor = "edges"), "'meshColor'")
  expect_error(shade3d(m, meshColor = "faces"), "'meshColor'")
})

test_that("shade3d() checks everything before drawing anything", {
  local_device3d()
  shade3d(tetrahedron3d())
  before <- rgl.scene()$shapes
  expect_error(shade3d(cuboctahedron3d(), front = "solid"), "'front'")
  expect_error(shade3d(cuboctahedron3d(), color = "nocolour"), "'color'")
  expect_error(shade3d(cuboctahedron3d(), alpha = 2), "'alpha'")
  expect_error(shade3d(cube3d(), texcoords = matrix(0, 3, 2)), "'texcoords'")
  expect_error(shade3d(cube3d(), override = NA), "'override'")
  bad <- cube3d()
  bad$ib[1, 1] <- 99
  expect_error(shade3d(bad), "outside 1 to 8")
  expect_error(shade3d(structure(list(vb = "a"), class = c("mesh3d", "shape3d"))), "'x'")
  expect_equal(rgl.scene()$shapes, before)
})

test_that("override and the mesh's own material and front/back", {
  local_device3d()
  m <- cube3d(col = "red", front = "lines")
  shade3d(m, col = "blue", override = FALSE, lit = FALSE)
  img <- snapshot_pixels("override")
  expect_gt(share_of_colour(img, c(255, 0, 0)), 0)
  expect_equal(share_of_colour(img, c(0, 0, 255)), 0)
  clear3d()
  shade3d(cube3d(col = "red"), col = "blue", lit = FALSE)
  img <- snapshot_pixels("override2")
  expect_gt(share_of_colour(img, c(0, 0, 255)), 0.2)
  expect_equal(share_of_colour(img, c(255, 0, 0)), 0)
})

test_that("shapelist3d() places copies and plot3d() draws a mesh", {
  local_device3d()
  sl <- shapelist3d(cube3d(), x = 1:3, y = 0, z = 0, size = 0.25, color = c("red", "blue"),
                    plot = FALSE)
  expect_s3_class(sl, "shapelist3d")
  expect_length(sl, 3)
  expect_equal(sl[[3]]$vb[1, 1], 3 - 0.25)
  expect_equal(sl[[3]]$material$color, "red")
  ids <- shade3d(sl)
  expect_length(ids, 3)
  expect_equal(lengths(lapply(addNormals(sl), `[[`, "normals")), rep(32L, 3))
  expect_error(shapelist3d("cube"), "'shapes'")
  ids <- plot3d(cube3d(), type = "wire", decorate = FALSE)
  expect_equal(nrow(rgl.scene()$shapes), 1L)  # plot3d() started a fresh scene
  plot3d(octahedron3d(), type = "dots", add = TRUE, decorate = FALSE)
  expect_equal(nrow(rgl.scene()$shapes), 2L)
  expect_error(plot3d(cube3d(), type = "solid"), "'type'")
})

test_that("a mesh of a million triangles is drawn over its shared vertices when unlit or with normals", {
  local_device3d()
  k <- 708
  g <- expand.grid(i = seq_len(k), j = seq_len(k))
  vb <- rbind(g$i / k, g$j / k, 0, 1)
  ij <- expand.grid(i = seq_len(k - 1), j = seq_len(k - 1))
  a <- ij$i + k * (ij$j - 1)
  it <- matrix(rbind(a, a + 1, a + 1 + k, a, a + 1 + k, a + k), nrow = 3)
  shade3d(tmesh3d(vb, it), color = "orange", lit = FALSE)
  s <- rgl.scene()$shapes
  expect_equal(s$vertices, k * k)
  expect_equal(s$primitives, ncol(it))
  expect_gt(ncol(it), 999000)
  clear3d()
  flat_normals <- cbind(rep(0, k * k), 0, 1)
  shade3d(tmesh3d(vb, it, normals = flat_normals), color = "orange")
  expect_equal(rgl.scene()$shapes$vertices, k * k)
})

test_that("as.mesh3d() reads shapes back from the scene, as rgl's rglId method", {
  local_device3d()
  id <- shade3d(cuboctahedron3d(col = rainbow(14), meshColor = "faces"))
  m <- as.mesh3d(id)
  expect_output(print(m), "48 vertices, 20 triangles")
  expect_equal(m$meshColor, "faces")
  # A triangle each, then the quads' two triangles each; like rgl, the
  # quads' colours start again from the first.
  expect_equal(m$material$color[c(1, 8, 9, 10)], grDevices::rgb(t(grDevices::col2rgb(rainbow(14)[c(1, 8, 1, 1)])), maxColorValue = 255))
  merged <- mergeVertices(m)
  expect_equal(ncol(merged$vb), 12L)
  expect_equal(sort(unique(as.vector(merged$it))), 1:12)
  points3d(1:3, 1:3, 1:3, color = c("red", "green", "blue"))
  all <- as.mesh3d()
  expect_equal(length(all$ip), 3L)
  expect_equal(all$meshColor, "vertices")
  expect_equal(tail(all$material$color, 3), c("#FF0000", "#00FF00", "#0000FF"))
  only <- as.mesh3d(rgl.scene()$shapes$id, type = "points")
  expect_null(only$it)
  expect_error(as.mesh3d(structure(999L, class = "rglId")), "'x'")
})

test_that("a mesh's texture coordinates map its texture", {
  local_device3d()
  view3d(0, 0, fov = 0)
  # Left half red, right half blue; the square's texcoords put it across x.
  pixels <- array(0, c(4, 4, 3))
  pixels[, 1:2, 1] <- 1
  pixels[, 3:4, 3] <- 1
  file <- tempfile(fileext = ".png")
  png::writePNG(pixels, file)
  sq <- mesh3d(x = c(-1, 1, 1, -1), y = c(-1, -1, 1, 1), z = 0, quads = 1:4,
               texcoords = cbind(c(0, 1, 1, 0), c(0, 0, 1, 1)))
  shade3d(sq, texture = file, lit = FALSE, color = "white", texminfilter = "nearest",
          texmagfilter = "nearest")
  img <- snapshot_pixels("mesh-texture")
  expect_equal(round(img[32, 20, 1:3]), c(255, 0, 0))
  expect_equal(round(img[32, 44, 1:3]), c(0, 0, 255))
})

test_that("shapelist3d() evaluates y, z, then x, as rgl's xyz.coords() does", {
  # So that rgl's example, shapelist3d(..., x = rnorm(10), y = rnorm(10), z = rnorm(10)),
  # puts the same random numbers on the same axes as in rgl.
  set.seed(3)
  shapes <- shapelist3d(cube3d(), x = rnorm(2), y = rnorm(2), z = rnorm(2), size = 0.1,
                        plot = FALSE)
  set.seed(3)
  y <- rnorm(2)
  z <- rnorm(2)
  x <- rnorm(2)
  centres <- t(vapply(shapes, function(s) rowMeans(s$vb[1:3, ] / rep(s$vb[4, ], each = 3)),
                      numeric(3)))
  expect_equal(unname(centres), cbind(x, y, z), ignore_attr = TRUE)
})

test_that("facing3d() keeps the triangles facing up, quads split, unused vertices dropped", {
  cube <- cube3d()
  top <- facing3d(cube)
  # The top quad, split in two; only its four corners stay.
  expect_null(top$ib)
  expect_equal(dim(top$it), c(3L, 2L))
  expect_equal(ncol(top$vb), 4L)
  expect_true(all(top$vb[3, ] / top$vb[4, ] == 1))
  bottom <- facing3d(cube, front = FALSE)
  expect_true(all(bottom$vb[3, ] / bottom$vb[4, ] == -1))
  # The four sides are flat seen from above: kept on both sides unless strict.
  expect_equal(ncol(facing3d(cube, strict = FALSE)$it), 10L)
  expect_equal(ncol(facing3d(cube, front = FALSE, strict = FALSE)$it), 10L)
  # Any direction: front and back share out the faces of a closed solid.
  ico <- icosahedron3d()
  d <- c(0.3, -0.5, 0.8)
  up <- facing3d(ico, up = d)
  down <- facing3d(ico, up = d, front = FALSE)
  expect_equal(ncol(up$it) + ncol(down$it), ncol(ico$it))
  xyz <- up$vb[1:3, ] / rep(up$vb[4, ], each = 3)
  normal <- function(k) {
    p <- xyz[, up$it[, k]]
    a <- p[, 2] - p[, 1]
    b <- p[, 3] - p[, 1]
    c(a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1])
  }
  expect_true(all(vapply(seq_len(ncol(up$it)), function(k) sum(normal(k) * d), 0) > 0))
  # A projection of one's own: looking down x.
  expect_equal(ncol(facing3d(cube, P = projectDown(c(1, 0, 0)))$it), 2L)
  expect_error(facing3d(cube, front = NA), "'front'")
  expect_error(facing3d(cube, strict = "no"), "'strict'")
  expect_error(facing3d(cube, P = diag(3)), "'P'")
  expect_error(facing3d(cube, up = c(0, 0)), "'up'")
})
