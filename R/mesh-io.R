# Reading meshes from OBJ, STL and PLY files. Each reader checks the whole
# file before it builds anything, and every error names `con` and says what
# is wrong with the file; no count read from a file allocates before it has
# been compared with the file's real size.

#' Read Wavefront OBJ files
#'
#' rgl's `readOBJ()`: reads the vertices (`v`), texture coordinates (`vt`),
#' normals (`vn`) and faces (`f`) of an OBJ file into a `"mesh3d"` object.
#' Faces may give their corners as `v`, `v/vt`, `v//vn` or `v/vt/vn`, with
#' positive indices or negative ones (counted back from the last vertex
#' read, as the OBJ format defines them). Triangles become the mesh's `it`
#' columns, quadrilaterals its `ib` columns, and larger polygons are split
#' into triangle fans from their first corner (rgl triangulates them with
#' `triangulate()`; a fan is the same for the convex polygons OBJ files
#' hold). Material properties, groups, objects, lines and points are not
#' read; as in rgl a warning lists the instructions ignored.
#'
#' A vertex used with several texture coordinates or normals is copied, one
#' copy per combination, so that each corner keeps its own (rgl averages
#' normals at a shared vertex; here a hard edge stays hard). When the file
#' has texture coordinates for some faces only, the other vertices get
#' `NA`.
#'
#' @param con A file name or a connection (compressed files are read too).
#' @param ... Passed on as `tmesh3d()` takes them: `material` (a list, e.g.
#'   `list(color = "white", texture = "texture.png")`) and `meshColor`.
#' @return A `"mesh3d"` object: `vb` (4 x n), `it` (3 x triangles), `ib` (4 x
#'   quads, when there are quads), `normals` and `texcoords` when the file
#'   has them, `material` and `meshColor`.
#' @seealso [readSTL()], [readPLY()].
#' @examples
#' f <- tempfile(fileext = ".obj")
#' writeLines(c("v 0 0 0", "v 1 0 0", "v 1 1 0", "v 0 1 0", "v 0.5 0.5 1",
#'              "f 1 2 3 4", "f 1 2 5", "f 2 3 5", "f 3 4 5", "f -1 -2 -5"), f)
#' m <- readOBJ(f, material = list(color = "orange"))
#' str(m$it)
#' open3d(windowRect = c(0, 0, 200, 200))
#' triangles3d(t(m$vb[1:3, m$it]), color = "orange")
#' quads3d(t(m$vb[1:3, m$ib]), color = "steelblue")
#' close3d()
#' @export
readOBJ <- function(con, ...) {
  label <- con_label(con)
  extra <- mesh_dots(...)
  lines <- read_mesh_lines(con, label)
  obj <- with_file_label(label, rglvtk_read_obj(lines))
  v <- matrix(obj$v, nrow = 3)
  w <- obj$w
  vt <- matrix(obj$vt, nrow = 2)
  vn <- matrix(obj$vn, nrow = 3)
  if (obj$short_faces > 0) {
    warning(sprintf("%s: %d faces with fewer than 3 corners ignored (first on line %d)",
                    label, obj$short_faces, obj$first_short_line), call. = FALSE)
  }
  corners <- obj$corners
  vi <- obj$vi
  ti <- obj$ti
  ni <- obj$ni

  nv <- ncol(v)
  vb <- rbind(v[1:3, , drop = FALSE], w)
  normals <- texcoords <- NULL
  if (any(!is.na(ti)) || any(!is.na(ni))) {
    # One vertex per distinct (v, vt, vn): the first combination of a
    # vertex keeps its column, the others are appended.
    # A number per (v, vt, vn) while it is exact in a double, else text.
    t0 <- ifelse(is.na(ti), 0, ti)
    n0 <- ifelse(is.na(ni), 0, ni)
    key <- if ((nv + 1) * (ncol(vt) + 1) * (ncol(vn) + 1) < 2^52) {
      vi + (nv + 1) * (t0 + (ncol(vt) + 1) * n0)
    } else {
      paste(vi, t0, n0)
    }
    first <- !duplicated(key)
    uv <- vi[first]
    keeps <- !duplicated(uv)
    column <- integer(length(uv))
    column[keeps] <- uv[keeps]
    column[!keeps] <- nv + seq_len(sum(!keeps))
    vi <- column[match(key, key[first])]
    vb <- cbind(vb, vb[, uv[!keeps], drop = FALSE])
    if (any(!is.na(ni))) {
      normals <- matrix(NA_real_, 3, ncol(vb))
      normals[, column] <- vn[, ni[first], drop = FALSE]
    }
    if (any(!is.na(ti))) {
      texcoords <- matrix(NA_real_, 2, ncol(vb))
      texcoords[, column] <- vt[, ti[first], drop = FALSE]
    }
  }
  start <- cumsum(c(0L, corners))[seq_along(corners)]
  tri <- corners == 3L
  quad <- corners == 4L
  big <- corners > 4L
  pick <- function(k, offset) vi[rep(start[k], each = length(offset)) + offset]
  it <- matrix(pick(which(tri), 1:3), nrow = 3)
  if (any(big)) {
    fan <- which(big)
    n <- corners[fan] - 2L
    s <- rep(start[fan], n)
    k <- sequence(n)
    it <- cbind(it, rbind(vi[s + 1L], vi[s + k + 1L], vi[s + k + 2L]))
  }
  ib <- if (any(quad)) matrix(pick(which(quad), 1:4), nrow = 4)

  if (obj$ignored_count > 0) {
    shown <- paste0('"', obj$ignored, '"', collapse = ", ")
    if (obj$ignored_count > 10) shown <- sprintf("%s and %.0f more", shown, obj$ignored_count - 10)
    warning(sprintf("Instructions %s ignored", shown), call. = FALSE)
  }
  new_mesh(vb, it, ib, normals, texcoords, extra$material, extra$meshColor)
}

#' Read STL files
#'
#' rgl's `readSTL()`: reads the triangles of an STL (stereolithography)
#' file, binary or ASCII, and draws them with [triangles3d()] or returns
#' their vertices. As in rgl, normals and colours in the file are not read.
#' `ascii = NA` (the default here, as in rgl after 1.0.1, whose default was
#' `FALSE`) tells the formats apart from the file: a binary STL's size is
#' exactly 84 bytes plus 50 per triangle its header counts, and an ASCII
#' one starts with `solid`.
#'
#' @param con A file name or a connection.
#' @param ascii `TRUE` for an ASCII file, `FALSE` for a binary one, `NA` to
#'   decide from the file.
#' @param plot Whether to draw the triangles.
#' @param ... If plotting, material arguments for [triangles3d()].
#' @return With `plot = TRUE`, the id of the triangles, invisibly; otherwise
#'   (visibly) a `3n x 3` matrix of the triangles' vertices, three rows per
#'   triangle.
#' @seealso [readOBJ()], [readPLY()].
#' @examples
#' # A binary STL of one tetrahedron, written by hand
#' f <- tempfile(fileext = ".stl")
#' p <- rbind(c(0, 0, 0), c(1, 0, 0), c(0, 1, 0), c(0, 0, 1))
#' faces <- list(c(1, 3, 2), c(1, 2, 4), c(2, 3, 4), c(3, 1, 4))
#' con <- file(f, "wb")
#' writeBin(raw(80), con)
#' writeBin(length(faces), con, size = 4, endian = "little")
#' for (k in faces) {
#'   writeBin(c(0, 0, 0, t(p[k, ])), con, size = 4, endian = "little")
#'   writeBin(0L, con, size = 2, endian = "little")
#' }
#' close(con)
#' readSTL(f, plot = FALSE)
#' open3d(windowRect = c(0, 0, 200, 200))
#' readSTL(f, col = "red")
#' close3d()
#' @export
readSTL <- function(con, ascii = NA, plot = TRUE, ...) {
  check_flag(ascii, "ascii", na_ok = TRUE)
  check_flag(plot, "plot")
  label <- con_label(con)
  bytes <- read_mesh_bytes(con, label)
  if (is.na(ascii)) ascii <- stl_is_ascii(bytes)
  vertices <- if (ascii) stl_ascii(bytes, label) else stl_binary(bytes, label)
  if (plot) {
    if (!nrow(vertices)) stop(label, ": the STL file has no triangles to plot", call. = FALSE)
    return(invisible(triangles3d(vertices, ...)))
  }
  vertices
}

#' Read PLY files
#'
#' Reads a PLY (Stanford polygon) file, ASCII or binary of either byte
#' order, into a `"mesh3d"` object. rgl 1.0.1
#' writes PLY files (its `writePLY()`) but has no reader; this one is
#' named as rgl names its others and takes the same arguments as
#' [readOBJ()]. Faces of three corners become `it` columns, of four `ib`
#' columns, larger ones triangle fans. Per-vertex normals (`nx ny nz`),
#' texture coordinates (`u v`, `s t` or `texture_u texture_v`) and colours
#' (`red green blue [alpha]`) are read; colours become the material's
#' `color` (and `alpha`) per vertex, unless `material` gives its own.
#' Colours of an integer type go from 0 to 255, of a floating-point type
#' from 0 to 1.
#'
#' rglvtk parses the file itself, not with VTK's `vtkPLYReader`, which
#' trusts its input. The elements may come in any order; other elements and
#' properties, lists too, are skipped; every count in the header is compared
#' with the bytes really there before anything is allocated from it. A file
#' that is not a valid PLY file (truncated, a count larger than the file can
#' hold or not in decimal digits, a list running past the end of its line or
#' of the file, a face referring to a vertex that does not exist) gives an
#' error naming `con`. Faces' own texture coordinates (`texcoord` lists) are
#' not read. Ctrl-C interrupts the read.
#'
#' @param con A file name or a connection.
#' @param ... `material` (a list) and `meshColor`, as for [readOBJ()].
#' @return A `"mesh3d"` object.
#' @seealso [readOBJ()], [readSTL()].
#' @examples
#' f <- tempfile(fileext = ".ply")
#' writeLines(c("ply", "format ascii 1.0", "element vertex 4",
#'              "property float x", "property float y", "property float z",
#'              "property uchar red", "property uchar green", "property uchar blue",
#'              "element face 2", "property list uchar int vertex_indices",
#'              "end_header",
#'              "0 0 0 255 0 0", "1 0 0 0 255 0", "1 1 0 0 0 255", "0 1 0 255 255 0",
#'              "3 0 1 2", "3 0 2 3"), f)
#' m <- readPLY(f)
#' m$it
#' m$material$color
#' open3d(windowRect = c(0, 0, 200, 200))
#' triangles3d(t(m$vb[1:3, m$it]), color = m$material$color[m$it])
#' close3d()
#' @export
readPLY <- function(con, ...) {
  label <- con_label(con)
  extra <- mesh_dots(...)
  bytes <- read_mesh_bytes(con, label)
  ply <- with_file_label(label, rglvtk_read_ply(bytes))
  n <- ncol(ply$vertices)
  material <- list()
  if (!is.null(ply$colors)) {
    rgb <- ply$colors
    material$color <- grDevices::rgb(rgb[1, ], rgb[2, ], rgb[3, ], maxColorValue = 255)
    if (nrow(rgb) == 4L) material$alpha <- rgb[4, ] / 255
  }
  if (!is.null(extra$material)) material[names(extra$material)] <- extra$material
  ib <- if (ncol(ply$quads)) ply$quads + 1L
  new_mesh(rbind(ply$vertices, rep(1, n)), ply$triangles + 1L, ib, ply$normals, ply$texcoords,
           material, extra$meshColor)
}

# --- helpers -------------------------------------------------------------------

# How errors name the file: 'con' ("path") or 'con' (description).
con_label <- function(con) {
  if (is.character(con)) {
    check_string(con, "con")
    return(sprintf("'con' (\"%s\")", con))
  }
  if (!inherits(con, "connection")) stop_arg("con", "must be a file name or a connection")
  sprintf("'con' (%s)", summary(con)$description)
}

# A reader's errors (src/io/) with the file's label in front; Ctrl-C
# stays an interrupt.
with_file_label <- function(label, expr) {
  tryCatch(expr, error = function(e) stop(label, ": ", conditionMessage(e), call. = FALSE))
}

# tmesh3d()'s arguments that the readers pass on; anything else is an error,
# as tmesh3d() would give.
mesh_dots <- function(...) {
  extra <- list(...)
  known <- c("material", "meshColor")
  if (length(extra) && (is.null(names(extra)) || any(!names(extra) %in% known))) {
    bad <- if (is.null(names(extra))) "" else setdiff(names(extra), known)[1]
    stop_arg(if (nzchar(bad %||% "")) bad else "...",
             "is not an argument of the mesh: use material = list(...) or meshColor")
  }
  if (!is.null(extra$material) && !is.list(extra$material)) stop_arg("material", "must be a list")
  extra$meshColor <- check_choice(extra$meshColor %||% "vertices", "meshColor",
                                  c("vertices", "faces", "legacy"))
  extra
}


# A "mesh3d" list as rgl's tmesh3d() builds it (the order of its elements
# too), with `ib` only when there are quads.
new_mesh <- function(vb, it, ib = NULL, normals = NULL, texcoords = NULL, material = NULL,
                     meshColor = "vertices") {
  storage.mode(vb) <- "double"
  dimnames(vb) <- NULL
  mesh <- list(vb = vb, material = if (is.null(material)) list() else material,
               normals = normals, texcoords = texcoords, meshColor = meshColor,
               it = matrix(as.integer(it), nrow = 3))
  if (!is.null(ib)) mesh$ib <- matrix(as.integer(ib), nrow = 4)
  structure(mesh, class = c("mesh3d", "shape3d"))
}

open_for_reading <- function(con, label, mode) {
  flush_snapshots()  # the file may be a snapshot still being written (R/snapshot.R)
  if (is.character(con)) {
    if (!file.exists(con)) stop(label, ": the file does not exist", call. = FALSE)
    if (dir.exists(con)) stop(label, ": is a directory, not a file", call. = FALSE)
    # Opening a FIFO by name would wait for a writer, for ever if none comes.
    kind <- rglvtk_file_kind(path.expand(con))
    if (kind != "regular") {
      stop(label, sprintf(": is a %s, not a regular file (a connection such as fifo() reads one)",
                          kind), call. = FALSE)
    }
    return(file(con, mode))
  }
  if (!isOpen(con)) {
    tryCatch(open(con, mode), error = function(e) {
      stop(label, ": cannot be opened: ", conditionMessage(e), call. = FALSE)
    })
  }
  con
}

read_mesh_lines <- function(con, label) {
  was_open <- inherits(con, "connection") && isOpen(con)
  opened <- open_for_reading(con, label, "rt")
  if (!was_open) on.exit(close(opened))
  tryCatch(readLines(opened, warn = FALSE), error = function(e) {
    stop(label, ": cannot be read: ", conditionMessage(e), call. = FALSE)
  })
}

# All of a file's bytes, in chunks, so that a connection of unknown length
# (a pipe, a URL, gzip) reads as a file does.
read_mesh_bytes <- function(con, label) {
  was_open <- inherits(con, "connection") && isOpen(con)
  opened <- open_for_reading(con, label, "rb")
  if (!was_open) on.exit(close(opened))
  chunks <- list()
  repeat {
    chunk <- tryCatch(readBin(opened, "raw", n = 1048576L), error = function(e) {
      stop(label, ": cannot be read: ", conditionMessage(e), call. = FALSE)
    })
    if (!length(chunk)) break
    chunks[[length(chunks) + 1L]] <- chunk
  }
  if (!length(chunks)) stop(label, ": the file is empty", call. = FALSE)
  do.call(c, chunks)
}

# The unsigned 32-bit count, as a double: readBin()'s integer would be NA
# for 2^31 and negative above.
stl_count <- function(bytes) sum(as.numeric(bytes[81:84]) * 256^(0:3))

stl_is_ascii <- function(bytes) {
  # Compared as bytes: rawToChar() fails on a binary header's NUL bytes.
  starts_solid <- length(bytes) >= 5 && identical(bytes[1:5], charToRaw("solid"))
  if (!starts_solid) return(FALSE)
  length(bytes) < 84 || 84 + 50 * stl_count(bytes) != length(bytes)
}

stl_binary <- function(bytes, label) {
  if (length(bytes) < 84) {
    stop(sprintf(paste("%s: %d bytes are too few for a binary STL file (80 bytes of header and",
                       "a 4-byte count); for an ASCII one use ascii = TRUE"), label, length(bytes)),
         call. = FALSE)
  }
  n <- stl_count(bytes)
  need <- 84 + 50 * n
  if (need > length(bytes)) {
    stop(sprintf(paste("%s: the binary STL header counts %.0f triangles, which need %.0f bytes,",
                       "but the file has %d (truncated file, or an ASCII STL: use ascii = TRUE)"),
                 label, n, need, length(bytes)), call. = FALSE)
  }
  if (n == 0) return(matrix(numeric(), 0, 3))
  body <- matrix(bytes[85:need], nrow = 50)
  xyz <- readBin(as.vector(body[13:48, ]), "numeric", size = 4, n = 9 * n, endian = "little")
  matrix(xyz, ncol = 3, byrow = TRUE)
}

stl_ascii <- function(bytes, label) {
  matrix(with_file_label(label, rglvtk_read_ascii_stl(bytes)), ncol = 3, byrow = TRUE)
}
