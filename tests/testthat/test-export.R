# Scene files (R/export.R, src/export, src/vtk/XmlExport): every export is
# read back by VTK's own readers (OBJ, PLY, STL, glTF, VTP, VTM), which share
# no code with the writers, and by small parsers here.

read_vtk <- function(path) rglvtk:::rglvtk_test_read_with_vtk(path)

# The issue's scene: points, lines, a translucent lit surface, a textured and
# a plain sphere, a text and a bbox.
full_scene <- function(env = parent.frame()) {
  open3d(windowRect = c(0, 0, 128, 128), offscreen = TRUE)
  withr::defer(close3d(), envir = env)
  tex <- tempfile(fileext = ".png")
  img <- array(0, c(8, 8, 3))
  img[, , 1] <- 1
  img[1:4, , 2] <- 1
  png::writePNG(img, tex)
  ids <- c(
    points = points3d(c(0, 1), c(0, 1), c(0, 1), color = "red"),
    lines = segments3d(c(0, 1), c(1, 0), c(0, 0), color = "blue"),
    surface = surface3d(c(0, 0.5, 1), c(0, 0.5, 1), matrix(c(0, 0.1, 0, 0.1, 0.2, 0.1, 0, 0.1, 0), 3),
                        color = "orange", alpha = 0.5),
    textured = spheres3d(0.25, 0.75, 0.5, radius = 0.1, color = "white", texture = tex),
    plain = spheres3d(0.75, 0.25, 0.5, radius = 0.1, color = "green"),
    text = text3d(0, 0, 1, "label")
  )
  bbox3d_id <- rgl.bbox()
  list(ids = ids, texture = tex)
}

expect_bounds <- function(b, lo, hi, tol = 1e-5) {
  expect_equal(b[c(1, 3, 5)], lo, tolerance = tol)
  expect_equal(b[c(2, 4, 6)], hi, tolerance = tol)
}

test_that("a sphere exports as the mesh the device draws, with its bounds, to every format", {
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  spheres3d(1, 2, 3, radius = 1, color = "red")
  # 32 segments around, 16 rings: 33 x 17 vertices, 32 x 16 quads of which
  # the two rings at the poles are triangles.
  tris <- 32 * 14 * 2 + 2 * 32
  for (ext in c("obj", "ply", "stl", "gltf", "glb", "vtp", "vtm")) {
    f <- tempfile(fileext = paste0(".", ext))
    switch(ext, obj = writeOBJ(f), ply = writePLY(f), stl = writeSTL(f),
           gltf = , glb = writeGLTF(f), writeVTK(f))
    r <- read_vtk(f)
    expect_equal(r$cells, tris, info = ext)
    expect_bounds(r$bounds, c(0, 1, 2), c(2, 3, 4), tol = 1e-3)
  }
})

test_that("the issue's scene exports to every format and opens in VTK's readers", {
  s <- full_scene()
  for (ext in c("obj", "ply", "stl", "gltf", "glb", "vtp", "vtm")) {
    f <- tempfile(fileext = paste0(".", ext))
    switch(ext, obj = writeOBJ(f), ply = writePLY(f), stl = writeSTL(f),
           gltf = , glb = writeGLTF(f), writeVTK(f))
    r <- read_vtk(f)
    expect_gt(r$points, 1000)
    # Every shape lies in the unit cube (points as icosahedra a little past it).
    expect_true(all(r$bounds[c(1, 3, 5)] >= -0.02 & r$bounds[c(1, 3, 5)] <= 0.01), info = ext)
    expect_true(all(r$bounds[c(2, 4, 6)] >= 0.99 & r$bounds[c(2, 4, 6)] <= 1.02), info = ext)
  }
  # glTF and VTK XML keep one block per shape, points, lines and text anchors
  # as such: the same vertices as the model draws.
  f <- tempfile(fileext = ".glb")
  writeGLTF(f)
  g <- read_vtk(f)
  v <- read_vtk({f2 <- tempfile(fileext = ".vtm"); writeVTK(f2); f2})
  expect_equal(g$blocks, 6)
  expect_equal(v$blocks, 6)
  expect_equal(g$points, v$points)
  expect_equal(g$cells, v$cells)
  expect_true("COLOR_0" %in% g$arrays)
  expect_true("RGBA" %in% v$arrays)
})

test_that("OBJ holds objects, normals, texture coordinates and optional points and lines", {
  s <- full_scene()
  f <- tempfile(fileext = ".obj")
  expect_identical(writeOBJ(f), f)
  l <- readLines(f)
  objects <- sub("^o ", "", grep("^o ", l, value = TRUE))
  # No text (OBJ holds none): five objects named by type and id.
  expect_equal(objects, paste0(c("points", "lines", "surface", "spheres", "spheres"),
                               s$ids[1:5]))
  expect_equal(sum(startsWith(l, "v ")), sum(startsWith(l, "vn ")))
  expect_gt(sum(startsWith(l, "vt ")), 0)  # the textured sphere's
  expect_false(any(startsWith(l, "p ") | startsWith(l, "l ")))
  writeOBJ(f, pointsAsPoints = TRUE, linesAsLines = TRUE, withNormals = FALSE,
           withTextures = FALSE, separateObjects = FALSE)
  l <- readLines(f)
  expect_equal(sum(startsWith(l, "p ")), 2)
  expect_equal(sum(startsWith(l, "l ")), 1)
  expect_false(any(startsWith(l, "vn ") | startsWith(l, "vt ") | startsWith(l, "o ")))
  # Faces index vertices that exist (OBJ counts from 1 over the whole file).
  idx <- as.integer(unlist(strsplit(sub("^f ", "", grep("^f ", l, value = TRUE)), " ")))
  expect_true(all(idx >= 1 & idx <= sum(startsWith(l, "v "))))
  # Only the chosen shapes; a connection works too.
  con <- file(f, "w")
  writeOBJ(con, ids = s$ids[["plain"]])
  close(con)
  expect_equal(grep("^o ", readLines(f), value = TRUE), paste0("o spheres", s$ids[["plain"]]))
})

test_that("points and lines become shapes of the radius relative to the scene's scale", {
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  points3d(c(0, 10), c(0, 10), c(0, 10))
  f <- tempfile(fileext = ".stl")
  writeSTL(f, pointRadius = 0.1)
  r <- read_vtk(f)
  expect_equal(r$cells, 2 * 20)  # two icosahedra
  # Scale 10 (all extents 10): radius 1 around each point (the icosahedron's
  # vertices reach t / sqrt(1 + t^2) along each axis, t the golden ratio).
  t <- (1 + sqrt(5)) / 2
  reach <- t / sqrt(1 + t^2)
  expect_bounds(r$bounds, rep(-reach, 3), rep(10 + reach, 3), tol = 1e-4)
  # A user shape (a tetrahedron), as a mesh3d-like list.
  tet <- list(vb = rbind(diag(3), 1)[, c(1, 2, 3, 3)], it = cbind(c(1, 2, 3), c(1, 2, 4)))
  tet$vb[, 4] <- c(0, 0, 0, 1)
  writeSTL(f, pointRadius = 0.1, pointShape = tet)
  expect_equal(read_vtk(f)$cells, 2 * 2)
  clear3d()
  segments3d(c(0, 2), c(0, 0), c(0, 0))
  writeSTL(f, lineSides = 6, lineRadius = 0.1)
  # Six sides of two triangles and two caps of six: 24; a scale of 1 (the
  # extents include zeros).
  r <- read_vtk(f)
  expect_equal(r$cells, 24)
  expect_equal(r$bounds[1:2], c(0, 2), tolerance = 1e-6)
  expect_equal(max(abs(r$bounds[3:6])), 0.1, tolerance = 1e-6)
})

test_that("PLY writes colours with alpha in ASCII and both binary orders, edges on request", {
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  triangles3d(c(0, 1, 0), c(0, 0, 1), c(0, 0, 0), color = "#FF8000", alpha = 0.5)
  f <- tempfile(fileext = ".ply")
  writePLY(f, format = "ascii")
  l <- readLines(f)
  expect_equal(l[1:2], c("ply", "format ascii 1.0"))
  expect_true("element vertex 3" %in% l)
  expect_true("element face 1" %in% l)
  body <- l[(which(l == "end_header") + 1):length(l)]
  v <- do.call(rbind, lapply(strsplit(body[1:3], " "), as.numeric))
  expect_equal(v[, 7:10], matrix(c(255, 128, 0, 128), 3, 4, byrow = TRUE))  # RGBA
  expect_equal(v[, 6], c(1, 1, 1))  # normal +z
  expect_equal(body[4], "3 0 1 2")
  for (fmt in c("little_endian", "big_endian")) {
    writePLY(f, format = fmt)
    r <- read_vtk(f)
    expect_equal(c(r$points, r$cells), c(3, 1), info = fmt)
    expect_bounds(r$bounds, c(0, 0, 0), c(1, 1, 0))
    expect_true("RGBA" %in% r$arrays)
  }
  clear3d()
  points3d(1:3, 0, 0)
  writePLY(f, format = "ascii", pointsAsEdges = TRUE, withColors = FALSE)
  l <- readLines(f)
  expect_true("element edge 3" %in% l)
  expect_false(any(grepl("property float nx|property uchar red", l)))
  expect_equal(utils::tail(l, 1), "2 2")
})

test_that("binary STL has the format's size and face normals; ASCII STL its records", {
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), 0)
  f <- tempfile(fileext = ".stl")
  writeSTL(f)
  expect_equal(file.size(f), 80 + 4 + 2 * 50)
  b <- readBin(f, "raw", file.size(f))
  expect_equal(readBin(b[81:84], "integer", size = 4, endian = "little"), 2L)
  expect_equal(readBin(b[85:96], "double", n = 3, size = 4, endian = "little"), c(0, 0, 1))
  writeSTL(f, ascii = TRUE)
  l <- readLines(f)
  expect_equal(sum(grepl("^facet normal 0 0 1$", l)), 2)
  expect_equal(sum(startsWith(l, "vertex")), 6)
})

test_that("glTF holds colours, normals, materials, the texture, lights, camera and labels", {
  s <- full_scene()
  f <- tempfile(fileext = ".gltf")
  writeGLTF(f)
  g <- jsonlite::fromJSON(f, simplifyVector = FALSE)
  expect_equal(g$asset$version, "2.0")
  types <- vapply(g$nodes[seq_along(s$ids)], function(n) n$extras$type, "")
  expect_equal(types, c("points", "lines", "surface", "spheres", "spheres", "texts"))
  modes <- vapply(g$meshes, function(m) m$primitives[[1]]$mode, 1)
  expect_equal(modes, c(0, 1, 4, 4, 4, 0))
  attrs <- lapply(g$meshes, function(m) names(m$primitives[[1]]$attributes))
  expect_true(all(c("POSITION", "NORMAL", "COLOR_0") %in% attrs[[3]]))
  expect_true("TEXCOORD_0" %in% attrs[[4]])
  expect_false("TEXCOORD_0" %in% attrs[[5]])
  expect_equal(g$materials[[3]]$alphaMode, "BLEND")        # the translucent surface
  expect_null(g$materials[[5]]$alphaMode)
  expect_true("KHR_materials_unlit" %in% names(g$materials[[1]]$extensions))  # points
  expect_null(g$materials[[5]]$extensions)                 # a lit sphere
  expect_equal(g$materials[[4]]$pbrMetallicRoughness$baseColorTexture$index, 0)
  expect_length(g$images, 1)
  expect_equal(g$nodes[[6]]$extras$labels, list("label"))
  expect_equal(g$cameras[[1]]$type, "perspective")
  expect_equal(length(g$extensions$KHR_lights_punctual$lights), 1)
  expect_equal(g$scenes[[1]]$extras$bbox$box$hi, list(1, 1, 1))
  expect_true(startsWith(g$buffers[[1]]$uri, "data:application/octet-stream;base64,"))
  # The embedded texture decodes to the 8 x 8 image written (red, top half yellow).
  bin <- jsonlite::base64_dec(sub("^data:[^,]*,", "", g$buffers[[1]]$uri))
  view <- g$bufferViews[[g$images[[1]]$bufferView + 1]]
  png <- png::readPNG(bin[view$byteOffset + seq_len(view$byteLength)])
  expect_equal(dim(png), c(8, 8, 4))
  expect_equal(png[1, 1, 1:3], c(1, 1, 0))
  expect_equal(png[8, 1, 1:3], c(1, 0, 0))
  # The surface's colours: orange with alpha 0.5, per vertex.
  acc <- g$accessors[[g$meshes[[3]]$primitives[[1]]$attributes$COLOR_0 + 1]]
  view <- g$bufferViews[[acc$bufferView + 1]]
  rgba <- as.integer(bin[view$byteOffset + 1:4])
  expect_equal(rgba, c(255, 165, 0, 128))
  expect_equal(acc$count, 9)
})

test_that("the glb container is valid and the camera sees what the device sees", {
  open3d(windowRect = c(0, 0, 200, 100), offscreen = TRUE)
  on.exit(close3d())
  spheres3d(0, 0, 0, radius = 1)
  view3d(theta = 30, phi = 20, fov = 40)
  f <- tempfile(fileext = ".glb")
  writeGLTF(f)
  b <- readBin(f, "raw", file.size(f))
  expect_equal(rawToChar(b[1:4]), "glTF")
  expect_equal(readBin(b[5:12], "integer", n = 2, size = 4, endian = "little"),
               c(2L, length(b)))
  jlen <- readBin(b[13:16], "integer", size = 4, endian = "little")
  expect_equal(rawToChar(b[17:20]), "JSON")
  g <- jsonlite::fromJSON(rawToChar(b[20 + seq_len(jlen)]), simplifyVector = FALSE)
  cam <- g$cameras[[1]]$perspective
  expect_equal(cam$aspectRatio, 2)
  # The data keep their own coordinates; the camera orbits instead: at theta
  # 30, phi 20 it looks at the centre from (sin 30 cos 20, sin 20, cos 30 cos 20).
  data <- g$nodes[[which(vapply(g$nodes, function(n) identical(n$name, "data"), NA))]]
  expect_equal(unlist(data$matrix), as.numeric(diag(4)))
  camnode <- g$nodes[[which(vapply(g$nodes, function(n) identical(n$name, "camera"), NA))]]
  m <- matrix(unlist(camnode$matrix), 4)
  dir <- m[1:3, 4] / sqrt(sum(m[1:3, 4]^2))
  expect_equal(dir, c(sinpi(30 / 180) * cospi(20 / 180), sinpi(20 / 180),
                      cospi(30 / 180) * cospi(20 / 180)), tolerance = 1e-6)
  expect_equal(m[1:3, 3], dir, tolerance = 1e-6)  # it looks back at the centre
  expect_equal(cam$zfar > cam$znear, TRUE)
})

test_that("VTK XML keeps one named block per shape with colours and normals", {
  s <- full_scene()
  f <- tempfile(fileext = ".vtm")
  writeVTK(f, ids = s$ids[c("surface", "plain")])
  r <- read_vtk(f)
  expect_equal(r$blocks, 2)
  expect_true(all(c("RGBA", "Normals") %in% r$arrays))
  x <- readLines(f)
  expect_true(any(grepl(paste0('name="surface', s$ids[["surface"]], '"'), x)))
  f <- tempfile(fileext = ".vtp")
  writeVTK(f, ids = s$ids[["surface"]])
  r <- read_vtk(f)
  expect_equal(c(r$points, r$cells), c(9, 8))
})

test_that("bad arguments are errors that name them, and leave the scene alone", {
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  points3d(1, 2, 3)
  before <- ids3d()
  f <- tempfile(fileext = ".obj")
  expect_error(writeOBJ(NA), "'con'")
  expect_error(writeOBJ(f, pointRadius = -1), "'pointRadius'")
  expect_error(writeOBJ(f, lineSides = 2), "'lineSides'")
  expect_error(writeOBJ(f, pointShape = list()), "'pointShape'")
  expect_error(writeOBJ(f, ids = 0), "'ids'")
  expect_error(writeOBJ(f, tags = "a"), "'tags'")
  expect_error(writePLY(f, format = "xml"), "'format'")
  expect_error(writeSTL(f, ascii = NA), "'ascii'")
  expect_error(writeGLTF(c("a", "b")), "'filename'")
  expect_error(writeVTK(tempfile(fileext = ".vtk")), "'filename'")
  expect_error(writeVTK(file.path(tempfile(), "x.vtm")), "'filename'")
  expect_error(writeOBJ(tempdir()), "'con'")
  expect_error(writeSTL(file.path(tempfile(), "no", "x.stl")), "'con'")
  expect_false(file.exists(f))
  expect_equal(ids3d(), before)
  # A text-mode connection takes text formats, not binary ones.
  con <- textConnection("out", "w", local = TRUE)
  writeOBJ(con)
  expect_error(writeSTL(con), "binary")
  close(con)
  expect_true(any(startsWith(out, "v ")))
})

test_that("snapshot3d() writes vector formats through rgl.postscript()", {
  open3d(windowRect = c(0, 0, 128, 128), offscreen = TRUE)
  on.exit(close3d())
  spheres3d(0, 0, 0, radius = 1, color = "red")
  text3d(0, 1.5, 0, "title")
  f <- tempfile(fileext = ".pdf")
  expect_identical(snapshot3d(f, fmt = "pdf"), f)
  expect_equal(rawToChar(readBin(f, "raw", 5)), "%PDF-")
  g <- tempfile(fileext = ".svg")
  snapshot3d(g, fmt = "svg")
  svg <- readLines(g, warn = FALSE)
  expect_true(any(grepl("<svg", svg)))
  expect_true(any(grepl("title", svg)))
  # The sphere's triangles are filled with shades of red.
  fills <- regmatches(svg, regexpr("fill=\"#[0-9a-f]{6}\"", svg))
  rgb <- grDevices::col2rgb(substr(fills, 7, 13))
  expect_gt(sum(rgb[1, ] > rgb[2, ] + 30 & abs(rgb[2, ] - rgb[3, ]) < 8), 100)
  e <- tempfile(fileext = ".eps")
  snapshot3d(e, fmt = "eps")
  expect_true(startsWith(readLines(e, n = 1), "%!PS-Adobe"))
  expect_error(snapshot3d(tempfile(), fmt = "jpeg"), "'fmt'")
})

# An ASCII STL's triangles as a 3 x 3 x n array [corner, xyz, triangle].
read_ascii_stl <- function(path) {
  l <- trimws(readLines(path))
  v <- do.call(rbind, lapply(strsplit(trimws(sub("^vertex", "", grep("^vertex", l, value = TRUE))), " +"),
                             as.numeric))
  aperm(array(t(v), c(3, 3, nrow(v) / 3)), c(2, 1, 3))
}

triangle_areas <- function(tri) {
  apply(tri, 3, function(t) {
    u <- t[2, ] - t[1, ]
    w <- t[3, ] - t[1, ]
    sqrt(sum(c(u[2] * w[3] - u[3] * w[2], u[3] * w[1] - u[1] * w[3], u[1] * w[2] - u[2] * w[1])^2)) / 2
  })
}

test_that("the same scene gives the triangles and objects rgl's writers give", {
  # rgl 1.0.1's files of this scene: ref/export/make-rgl-references.R.
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  triangles3d(c(0, 1, 0, 2, 3, 2), c(0, 0, 1, 0, 0, 1), c(0, 0, 0, 1, 1, 1), color = "red")
  quads3d(c(0, 1, 1, 0), c(0, 0, 1, 1), c(2, 2, 2, 2), color = "blue")
  surface3d(1:4, 1:3, matrix(c(1, 2, 1, 2, 3, 2, 1, 2, 1, 0, 1, 0), 4, 3), color = "orange")
  f <- tempfile(fileext = ".stl")
  writeSTL(f, ascii = TRUE)
  ours <- read_ascii_stl(f)
  theirs <- read_ascii_stl(test_path("ref", "export", "rgl-mesh.stl"))
  expect_equal(dim(ours), dim(theirs))  # 16 triangles
  expect_equal(sum(triangle_areas(ours)), sum(triangle_areas(theirs)), tolerance = 1e-6)
  expect_equal(apply(ours, 2, range), apply(theirs, 2, range))
  # The same corners, each used as often (quads may split along the other diagonal).
  key <- function(t) sort(apply(matrix(aperm(t, c(2, 1, 3)), 3), 2, paste, collapse = ","))
  expect_equal(unique(key(ours)), unique(key(theirs)))
  o <- tempfile(fileext = ".obj")
  writeOBJ(o)
  strip <- function(x) sub("[0-9]+$", "", grep("^o ", x, value = TRUE))
  expect_equal(strip(readLines(o)), strip(readLines(test_path("ref", "export", "rgl-mesh-obj.txt"))))
  p <- tempfile(fileext = ".ply")
  writePLY(p, format = "ascii")
  faces <- function(x) as.integer(sub("element face ", "", grep("^element face", x, value = TRUE)))
  expect_equal(faces(readLines(p)), 16)
  # rgl keeps the quad whole (15 faces); both have the same vertices' bounds.
  expect_equal(read_vtk(p)$bounds, read_vtk(test_path("ref", "export", "rgl-mesh.ply"))$bounds)
})

test_that("sprites export facing the camera of the window", {
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  sprites3d(0, 0, 0, radius = 1)
  view3d(theta = 40, phi = 25)
  f <- tempfile(fileext = ".stl")
  writeSTL(f)
  b <- readBin(f, "raw", file.size(f))
  normal <- readBin(b[85:96], "double", n = 3, size = 4, endian = "little")
  g <- tempfile(fileext = ".gltf")
  writeGLTF(g)
  nodes <- jsonlite::fromJSON(g, simplifyVector = FALSE)$nodes
  cam <- nodes[[which(vapply(nodes, function(n) identical(n$name, "camera"), NA))]]
  towards <- unlist(cam$matrix)[9:11]  # the camera's +z: back towards the viewer
  expect_equal(abs(sum(normal * towards)), 1, tolerance = 1e-4)
})

test_that("point lights export: glTF point lights where they are, SVG lit by them", {
  open3d(windowRect = c(0, 0, 128, 128), offscreen = TRUE)
  on.exit(close3d())
  x <- seq(-1, 1, length.out = 21)
  surface3d(x, x, matrix(0, 21, 21), color = "white", specular = "black")
  clear3d("lights")
  light3d(x = 0.5, y = 0.25, z = 0.4, viewpoint.rel = FALSE, diffuse = "gold")
  light3d(x = 0, y = 0, z = 0, diffuse = "grey20")
  light3d(theta = 20, phi = 10, diffuse = "grey10")
  f <- tempfile(fileext = ".gltf")
  writeGLTF(f)
  g <- jsonlite::fromJSON(f, simplifyVector = FALSE)
  defs <- g$extensions$KHR_lights_punctual$lights
  expect_equal(vapply(defs, function(d) d$type, ""), c("point", "point", "directional"))
  expect_null(defs[[1]]$range)  # no attenuation
  expect_equal(unlist(defs[[1]]$color), as.numeric(col2rgb("gold")) / 255)
  nodes <- Filter(function(n) !is.null(n$extensions$KHR_lights_punctual), g$nodes)
  expect_equal(unlist(nodes[[1]]$translation), c(0.5, 0.25, 0.4))
  expect_equal(unlist(nodes[[2]]$translation), c(0, 0, 0))
  # The scene light under the data node, the viewer's under the camera.
  node_index <- function(n) which(vapply(g$nodes, identical, TRUE, n)) - 1
  camera <- Filter(function(n) !is.null(n$camera), g$nodes)[[1]]
  expect_true(node_index(nodes[[2]]) %in% unlist(camera$children))
  expect_false(node_index(nodes[[1]]) %in% unlist(camera$children))
  # Vector output: the floor's triangles are shaded by distance from the lamp.
  s <- tempfile(fileext = ".svg")
  snapshot3d(s, fmt = "svg")
  svg <- readLines(s, warn = FALSE)
  fills <- regmatches(svg, gregexpr("fill=\"#[0-9a-f]{6}\"", svg))
  rgb <- grDevices::col2rgb(substr(unlist(fills), 7, 13))
  expect_gt(diff(range(rgb[1, ])), 80)
})
