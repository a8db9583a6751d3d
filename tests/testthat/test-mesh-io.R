# readOBJ(), readSTL() and readPLY(): small files written here, read back;
# malformed files give errors that name 'con', and never crash.

write_lines_file <- function(lines, ext) {
  f <- tempfile(fileext = ext)
  writeLines(lines, f)
  f
}

# Triangles as a set: each column sorted, then the columns in order.
triangle_set <- function(it) {
  s <- apply(it, 2, sort)
  s[, do.call(order, as.data.frame(t(s))), drop = FALSE]
}

# ---- OBJ ----------------------------------------------------------------------

test_that("readOBJ reads a plain OBJ file as rgl 1.0.1 does", {
  f <- write_lines_file(c("# plain", "v 0 0 0", "v 1 0 0", "v 1 1 0", "v 0 1 0", "v 0.5 0.5 1",
                          "v 1.5 0.5 0", "f 1 2 3 4", "f 1 2 5", "f 2 3 5", "f 1 2 6 3 4"), ".obj")
  m <- readOBJ(f)
  # rgl 1.0.1's readOBJ() of the same file (computed in a separate process).
  rgl <- list(vb = structure(c(0, 0, 0, 1, 1, 0, 0, 1, 1, 1, 0, 1, 0, 1, 0, 1, 0.5, 0.5, 1, 1,
                               1.5, 0.5, 0, 1), dim = c(4L, 6L)),
              it = structure(c(1, 2, 5, 2, 3, 5, 1, 6, 3, 1, 2, 6, 3, 4, 1), dim = c(3L, 5L)),
              ib = structure(c(1, 2, 3, 4), dim = c(4L, 1L)))
  expect_s3_class(m, "mesh3d")
  expect_identical(class(m), c("mesh3d", "shape3d"))
  expect_identical(names(m), c("vb", "material", "normals", "texcoords", "meshColor", "it", "ib"))
  expect_equal(m$vb, rgl$vb)
  expect_equal(m$ib, rgl$ib, ignore_attr = TRUE)
  expect_equal(m$it[, 1:2], rgl$it[, 1:2], ignore_attr = TRUE)
  # The pentagon: a fan here, rgl's ear clipping there; the same three triangles.
  expect_equal(triangle_set(m$it[, 3:5]), triangle_set(rgl$it[, 3:5]), ignore_attr = TRUE)
  expect_null(m$normals)
  expect_null(m$texcoords)
  expect_identical(m$material, list())
  expect_identical(m$meshColor, "vertices")
})

test_that("readOBJ reads normals, texture coordinates, negative indices and quads", {
  f <- write_lines_file(c(
    "v 0 0 0", "v 1 0 0", "v 1 1 0", "v 0 1 0",
    "vt 0 0", "vt 1 0", "vt 1 1", "vt 0 1",
    "vn 0 0 1", "vn 0 0 -1",
    "f 1/1/1 2/2/1 3/3/1 4/4/1",       # a quad, all attributes
    "f -4/-4/-1 -2/-2/-1 -3/-3/-1",     # negative indices: 1, 3, 2 with the second normal
    "f 1//1 2//1 3//1"), ".obj")        # v//vn: the same vertices, normal 1, no texture
  m <- readOBJ(f, material = list(color = "red"))
  expect_identical(m$material, list(color = "red"))
  expect_equal(dim(m$ib), c(4L, 1L))
  expect_equal(dim(m$it), c(3L, 2L))
  # Each distinct (v, vt, vn) is one vertex: 4 for the quad, 3 more for the
  # back face (other normal), 3 for the last (no texture).
  expect_equal(ncol(m$vb), 10L)
  corner <- function(k) m$vb[1:3, k]
  expect_equal(t(sapply(m$ib[, 1], corner)), rbind(c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0)))
  expect_equal(t(sapply(m$it[, 1], corner)), rbind(c(0, 0, 0), c(1, 1, 0), c(1, 0, 0)))
  expect_equal(m$normals[, m$ib[, 1]], matrix(c(0, 0, 1), 3, 4))
  expect_equal(m$normals[, m$it[, 1]], matrix(c(0, 0, -1), 3, 3))
  expect_equal(m$normals[, m$it[, 2]], matrix(c(0, 0, 1), 3, 3))
  expect_equal(m$texcoords[, m$ib[, 1]], cbind(c(0, 0), c(1, 0), c(1, 1), c(0, 1)))
  expect_equal(m$texcoords[, m$it[, 1]], cbind(c(0, 0), c(1, 1), c(1, 0)))
  expect_true(all(is.na(m$texcoords[, m$it[, 2]])))
  expect_true(all(m$vb[4, ] == 1))
})

test_that("readOBJ: w, trailing comments, other instructions, connections", {
  f <- write_lines_file(c("mtllib x.mtl", "o thing", "v 0 0 0 2  # w = 2", "v 1 0 0 0.1 0.2 0.3",
                          "v 0 1 0", "g part", "usemtl red", "s 1", "f 1 2 3 # a comment", "l 1 2"),
                        ".obj")
  expect_warning(m <- readOBJ(f), 'Instructions "mtllib", "o", "g", "usemtl", "s", "l" ignored',
                 fixed = TRUE)
  expect_equal(m$vb, rbind(c(0, 1, 0), c(0, 0, 1), c(0, 0, 0), c(2, 1, 1)))
  expect_equal(m$it, matrix(1:3, 3))
  # A gzip-compressed file, and an open connection.
  gz <- tempfile(fileext = ".obj.gz")
  con <- gzfile(gz, "w")
  writeLines(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1 2 3"), con)
  close(con)
  expect_equal(readOBJ(gz)$it, matrix(1:3, 3))
  con <- file(gz)
  expect_equal(ncol(readOBJ(con)$vb), 3L)
  con <- textConnection(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "v 1 1 0", "f 1 2 4 3"))
  on.exit(close(con))
  expect_equal(readOBJ(con)$ib, matrix(c(1L, 2L, 4L, 3L), 4))
})

test_that("malformed OBJ files give errors naming 'con' and the line", {
  bad <- list(
    list(c("v 0 0", "f 1 2 3"), "line 1: 'v' needs at least 3 numbers"),
    list(c("v 0 0 x"), "line 1: 'v' has a value that is not a number"),
    list(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1 2 4"), "line 4: \"4\" refers to vertex 4, but there are 3"),
    list(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1 2 0"), "line 4: \"0\" is not a valid index"),
    list(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1 2 -5"), "refers to vertex -1, but there are 3"),
    list(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1/2 2/2 3/2"), "refers to texture coordinate 2, but there are 0"),
    list(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1//x 2 3"), "\"1//x\" is not a valid index"),
    list(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f /1 2 3"), "line 4: a face corner has no vertex index"),
    list(c("vn 0 0"), "line 1: 'vn' needs at least 3 numbers"))
  for (case in bad) {
    f <- write_lines_file(case[[1]], ".obj")
    expect_error(readOBJ(f), paste0("'con' (\"", f, "\"): "), fixed = TRUE)
    expect_error(readOBJ(f), case[[2]], fixed = TRUE)
  }
  expect_error(readOBJ(file.path(tempdir(), "no-such.obj")), "'con' .*the file does not exist")
  expect_error(readOBJ(tempdir()), "'con' .*is a directory")
  expect_error(readOBJ(42), "'con' must be a file name or a connection")
  garbage <- tempfile(fileext = ".obj")
  set.seed(1)
  writeBin(as.raw(sample(0:255, 5000, TRUE)), garbage)
  expect_error(suppressWarnings(readOBJ(garbage)), "'con' .*has no vertices \\('v' lines\\)")
  expect_error(readOBJ(write_lines_file("# nothing", ".obj")), "has no vertices")
  f <- write_lines_file(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1 2 3"), ".obj")
  expect_error(readOBJ(f, colour = "red"), "'colour' is not an argument of the mesh")
  expect_error(readOBJ(f, material = "red"), "'material' must be a list")
  expect_error(readOBJ(f, meshColor = "edges"), "'meshColor' must be one of")
  expect_warning(m <- readOBJ(write_lines_file(c("v 0 0 0", "v 1 0 0", "v 0 1 0", "f 1 2", "f 1 2 3"),
                                               ".obj")),
                 "1 faces with fewer than 3 corners ignored \\(first on line 4\\)")
  expect_equal(m$it, matrix(1:3, 3))
})

# ---- STL ----------------------------------------------------------------------

tetra_points <- rbind(c(0, 0, 0), c(1, 0, 0), c(0, 1, 0), c(0, 0, 1))
tetra_faces <- list(c(1, 3, 2), c(1, 2, 4), c(2, 3, 4), c(3, 1, 4))
tetra_vertices <- do.call(rbind, lapply(tetra_faces, function(k) tetra_points[k, ]))

write_binary_stl <- function(vertices, header = raw(80), count = nrow(vertices) / 3) {
  f <- tempfile(fileext = ".stl")
  con <- file(f, "wb")
  writeBin(header, con)
  writeBin(as.integer(count), con, size = 4, endian = "little")
  for (i in seq_len(nrow(vertices) / 3)) {
    writeBin(c(0, 0, 1, t(vertices[3 * i - 2:0, ])), con, size = 4, endian = "little")
    writeBin(0L, con, size = 2, endian = "little")
  }
  close(con)
  f
}

ascii_stl_lines <- function(vertices) {
  body <- unlist(lapply(seq_len(nrow(vertices) / 3), function(i) {
    c("  facet normal 0 0 1", "    outer loop",
      sprintf("      vertex %g %g %g", vertices[3 * i - 2:0, 1], vertices[3 * i - 2:0, 2],
              vertices[3 * i - 2:0, 3]),
      "    endloop", "  endfacet")
  }))
  c("solid test", body, "endsolid test")
}

test_that("readSTL reads binary and ASCII files, told or detecting which", {
  v <- tetra_vertices * 0.5 + 0.25
  bin <- write_binary_stl(v)
  asc <- write_lines_file(ascii_stl_lines(v), ".stl")
  expect_identical(file.size(bin), 84 + 50 * 4)
  expect_equal(readSTL(bin, plot = FALSE), v)
  expect_equal(readSTL(bin, ascii = FALSE, plot = FALSE), v)
  expect_equal(readSTL(asc, plot = FALSE), v)
  expect_equal(readSTL(asc, ascii = TRUE, plot = FALSE), v)
  # A binary file whose header starts with "solid", as some exporters write.
  header <- c(charToRaw("solid binary"), raw(68))
  expect_equal(readSTL(write_binary_stl(v, header = header), plot = FALSE), v)
  # Windows line ends, and a connection.
  crlf <- tempfile(fileext = ".stl")
  writeBin(charToRaw(paste0(paste(ascii_stl_lines(v), collapse = "\r\n"), "\r\n")), crlf)
  expect_equal(readSTL(crlf, plot = FALSE), v)
  expect_equal(readSTL(file(bin), plot = FALSE), v)
  expect_equal(dim(readSTL(write_binary_stl(matrix(numeric(), 0, 3)), plot = FALSE)), c(0L, 3L))
})

test_that("readSTL(plot = TRUE) draws the triangles with triangles3d()", {
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  bin <- write_binary_stl(tetra_vertices)
  id <- withVisible(readSTL(bin, col = "red"))
  expect_false(id$visible)
  expect_identical(ids3d()$id, as.integer(id$value))
  shape <- rgl.scene()$shapes
  expect_identical(shape$kind, "triangles")
  expect_equal(c(shape$vertices, shape$primitives), c(12, 4))
  img <- snapshot_pixels("readSTL")
  red <- img[, , 1] > 100 & img[, , 2] < 40 & img[, , 3] < 40
  expect_gt(mean(red), 0.02)
  expect_equal(mean(img[, , 2] > 100 & img[, , 1] < 40), 0)
})

test_that("malformed STL files give errors naming 'con', before allocating", {
  v <- tetra_vertices
  bin <- write_binary_stl(v)
  bytes <- readBin(bin, "raw", file.size(bin))
  cut <- tempfile(fileext = ".stl")
  writeBin(bytes[1:150], cut)
  expect_error(readSTL(cut, plot = FALSE),
               paste0("'con' (\"", cut, "\"): the binary STL header counts 4 triangles, which need 284 ",
                      "bytes, but the file has 150"),
               fixed = TRUE)
  huge <- write_binary_stl(v, count = -2L)   # 2^32 - 2 triangles
  elapsed <- system.time(err <- tryCatch(readSTL(huge, plot = FALSE), error = identity))[["elapsed"]]
  expect_match(conditionMessage(err), "counts 4294967294 triangles, which need 214748364784 bytes")
  expect_lt(elapsed, 2)
  short <- tempfile(fileext = ".stl")
  writeBin(bytes[1:40], short)
  expect_error(readSTL(short, ascii = FALSE, plot = FALSE), "'con' .*40 bytes are too few for a binary STL")
  expect_error(readSTL(bin, ascii = TRUE, plot = FALSE), "'con' .*(binary data|starts with \"solid\")")
  lines <- ascii_stl_lines(v)
  no_vertex <- write_lines_file(lines[-5], ".stl")
  expect_error(readSTL(no_vertex, plot = FALSE), "'con' .*facet 1 has 2 vertices, not 3")
  truncated <- write_lines_file(lines[1:19], ".stl")
  expect_error(readSTL(truncated, plot = FALSE), "'con' .*facet 3 has 2 vertices")
  nan <- lines
  nan[4] <- "      vertex 0 zero 0"
  expect_error(readSTL(write_lines_file(nan, ".stl"), plot = FALSE), "'con' .*line 4: a vertex needs 3 numbers")
  expect_error(readSTL(write_lines_file("hello", ".stl"), ascii = TRUE, plot = FALSE),
               "'con' .*starts with \"solid\"")
  empty <- tempfile(fileext = ".stl")
  file.create(empty)
  expect_error(readSTL(empty, plot = FALSE), "'con' .*the file is empty")
  expect_error(readSTL(bin, ascii = "yes"), "'ascii' must be TRUE, FALSE or NA")
  expect_error(readSTL(bin, plot = NA), "'plot' must be TRUE or FALSE")
  open3d(windowRect = c(0, 0, 64, 64), offscreen = TRUE)
  on.exit(close3d())
  expect_error(readSTL(write_binary_stl(matrix(numeric(), 0, 3))), "'con' .*no triangles to plot")
  expect_length(ids3d()$id, 0)
})

# ---- PLY ----------------------------------------------------------------------

ply_vertices <- rbind(c(0, 0, 0), c(1, 0, 0), c(1, 1, 0), c(0, 1, 0), c(0.5, 0.5, 1), c(2, 0.5, 0))
ply_normals <- rbind(c(0, 0, 1), c(0, 0, 1), c(0, 1, 0), c(1, 0, 0), c(0, 0, -1), c(0.6, 0.8, 0))
ply_uv <- rbind(c(0, 0), c(1, 0), c(1, 1), c(0, 1), c(0.5, 0.5), c(0.25, 0.75))
ply_rgb <- rbind(c(255, 0, 0), c(0, 255, 0), c(0, 0, 255), c(255, 255, 0), c(10, 20, 30), c(0, 0, 0))
ply_faces <- list(c(0, 1, 2, 3), c(0, 1, 4), c(1, 2, 4), c(1, 5, 2, 4, 3))   # quad, 2 triangles, pentagon

ply_header <- function(format, nv = 6, nf = length(ply_faces)) {
  c("ply", paste("format", format, "1.0"), "comment written by test-mesh-io.R",
    sprintf("element vertex %.0f", nv),
    paste("property", c("float x", "float y", "float z", "float nx", "float ny", "float nz",
                        "float u", "float v", "uchar red", "uchar green", "uchar blue")),
    sprintf("element face %.0f", nf), "property list uchar int vertex_indices", "end_header")
}

write_ascii_ply <- function(header = ply_header("ascii")) {
  rows <- sprintf("%g %g %g %g %g %g %g %g %d %d %d", ply_vertices[, 1], ply_vertices[, 2],
                  ply_vertices[, 3], ply_normals[, 1], ply_normals[, 2], ply_normals[, 3],
                  ply_uv[, 1], ply_uv[, 2], ply_rgb[, 1], ply_rgb[, 2], ply_rgb[, 3])
  faces <- vapply(ply_faces, function(k) paste(length(k), paste(k, collapse = " ")), "")
  write_lines_file(c(header, rows, faces), ".ply")
}

write_binary_ply <- function(endian = "little", header = ply_header(paste0("binary_", endian, "_endian"))) {
  f <- tempfile(fileext = ".ply")
  con <- file(f, "wb")
  writeBin(charToRaw(paste0(paste(header, collapse = "\n"), "\n")), con)
  for (i in seq_len(nrow(ply_vertices))) {
    writeBin(c(ply_vertices[i, ], ply_normals[i, ], ply_uv[i, ]), con, size = 4, endian = endian)
    writeBin(as.raw(ply_rgb[i, ]), con)
  }
  for (k in ply_faces) {
    writeBin(as.raw(length(k)), con)
    writeBin(as.integer(k), con, size = 4, endian = endian)
  }
  close(con)
  f
}

expect_ply_mesh <- function(m) {
  expect_identical(class(m), c("mesh3d", "shape3d"))
  expect_equal(m$vb, rbind(t(ply_vertices), 1), tolerance = 1e-7)
  expect_equal(m$ib, matrix(c(1L, 2L, 3L, 4L), 4))
  # Triangles, then the pentagon's fan from its first corner.
  expect_equal(m$it, cbind(c(1, 2, 5), c(2, 3, 5), c(2, 6, 3), c(2, 3, 5), c(2, 5, 4)),
               ignore_attr = TRUE)
  expect_equal(m$normals, t(ply_normals), tolerance = 1e-7)
  expect_equal(m$texcoords, t(ply_uv), tolerance = 1e-7)
  expect_identical(m$material$color, grDevices::rgb(ply_rgb, maxColorValue = 255))
  expect_identical(m$meshColor, "vertices")
}

test_that("readPLY reads ASCII and binary (both byte orders) files", {
  expect_ply_mesh(readPLY(write_ascii_ply()))
  expect_ply_mesh(readPLY(write_binary_ply("little")))
  expect_ply_mesh(readPLY(write_binary_ply("big")))
  expect_ply_mesh(readPLY(file(write_binary_ply("little"))))
  m <- readPLY(write_ascii_ply(), material = list(color = "white", shininess = 5), meshColor = "faces")
  expect_identical(m$material, list(color = "white", shininess = 5))
  expect_identical(m$meshColor, "faces")
  # Only positions, with alpha colours and no faces: a point cloud.
  f <- write_lines_file(c("ply", "format ascii 1.0", "element vertex 2", "property double x",
                          "property double y", "property double z", "property uchar red",
                          "property uchar green", "property uchar blue", "property uchar alpha",
                          "end_header", "0 0 0 255 0 0 255", "1 2 3 0 0 255 51"), ".ply")
  m <- readPLY(f)
  expect_equal(m$vb, cbind(c(0, 0, 0, 1), c(1, 2, 3, 1)))
  expect_equal(dim(m$it), c(3L, 0L))
  expect_null(m$ib)
  expect_equal(m$material$alpha, c(1, 0.2))
})

test_that("malformed PLY files give errors naming 'con', never a crash", {
  expect_ply_error <- function(f, pattern) {
    expect_error(readPLY(f), paste0("'con' (\"", f, "\"): "), fixed = TRUE)
    expect_error(readPLY(f), pattern)
  }
  good <- write_binary_ply("little")
  bytes <- readBin(good, "raw", file.size(good))
  at <- function(b) { f <- tempfile(fileext = ".ply"); writeBin(b, f); f }
  expect_ply_error(at(bytes[1:(length(bytes) - 7)]), "truncated|past the end|more than the rest")
  expect_ply_error(write_binary_ply(header = ply_header("binary_little_endian", nv = 3e9)),
                   "count must be a whole number from 0 to 2\\^31 - 1")
  elapsed <- system.time(expect_ply_error(
    write_binary_ply(header = ply_header("binary_little_endian", nv = 2e8)),
    "declares 200000000 'vertex' elements, which need at least 7.0 GB, but only 274 bytes follow"))[["elapsed"]]
  expect_lt(elapsed, 2)
  expect_ply_error(write_ascii_ply(header = ply_header("ascii", nf = 1e8)),
                   "declares 100000000 'face' elements")
  expect_ply_error(write_ascii_ply(header = ply_header("ascii", nf = 5)), "'face' elements|truncated")
  expect_ply_error(at(charToRaw("hello world")), "not a PLY file")
  expect_ply_error(at(charToRaw("ply\nformat ascii 1.0\nelement vertex 1\n")), "no \"end_header\"")
  expect_ply_error(at(charToRaw("ply\nformat zip 1.0\nend_header\n")), "unknown format \"zip\"")
  expect_ply_error(at(charToRaw("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n")),
                   "'vertex' element has no property 'y'")
  expect_ply_error(at(charToRaw("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list float int vertex_indices\nend_header\n0 0 0\n1 0\n")),
                   "count type must be an integer type")
  bad_index <- c("ply", "format ascii 1.0", "element vertex 3", "property float x", "property float y",
                 "property float z", "element face 1", "property list uchar int vertex_indices",
                 "end_header", "0 0 0", "1 0 0", "0 1 0")
  expect_ply_error(write_lines_file(c(bad_index, "3 0 1 3"), ".ply"),
                   "face 1 refers to vertex index 3, but the file has 3 vertices")
  expect_ply_error(write_lines_file(c(bad_index, "3 0 -1 2"), ".ply"), "vertex index -1")
  expect_ply_error(write_lines_file(c(bad_index, "200 0 1 2"), ".ply"),
                   "the list 'vertex_indices' has a count that does not match its values")
  expect_ply_error(write_lines_file(c(bad_index[1:10], "1 zero 0", "0 1 0", "3 0 1 2"), ".ply"),
                   "vertex 2 \\(body line 2\\): \"zero\" is not a number")
  # A binary face list whose count runs past the end of the file.
  long <- bytes
  long[length(long) - 4 * 5] <- as.raw(250)
  expect_ply_error(at(long), "has 250 entries, more than the rest of the file holds")
  expect_error(readPLY(file.path(tempdir(), "none.ply")), "'con' .*does not exist")
})

test_that("readPLY survives every truncation and random damage of a binary file", {
  good <- write_binary_ply("little")
  bytes <- readBin(good, "raw", file.size(good))
  f <- tempfile(fileext = ".ply")
  outcomes <- character()
  for (n in seq(1, length(bytes) - 1, by = 3)) {
    writeBin(bytes[seq_len(n)], f)
    r <- tryCatch({
      readPLY(f)
      "read"
    }, error = function(e) if (grepl("'con' (", conditionMessage(e), fixed = TRUE)) "error" else "other")
    outcomes <- c(outcomes, r)
  }
  expect_true(all(outcomes == "error"))
  set.seed(18)
  body <- which(seq_along(bytes) > length(bytes) - 6 * 35 - 4 * 21)
  for (k in 1:60) {
    damaged <- bytes
    hit <- sample(body, 3)
    damaged[hit] <- as.raw(sample(0:255, 3, replace = TRUE))
    writeBin(damaged, f)
    r <- tryCatch({
      m <- readPLY(f)
      if (inherits(m, "mesh3d") && all(m$it >= 1 & m$it <= ncol(m$vb))) "read" else "bad mesh"
    }, error = function(e) if (grepl("'con' (", conditionMessage(e), fixed = TRUE)) "error" else "other",
    warning = function(w) "warning")
    outcomes <- c(outcomes, r)
  }
  expect_true(all(outcomes %in% c("read", "error", "warning")))
  expect_true(any(outcomes == "read"))
})
