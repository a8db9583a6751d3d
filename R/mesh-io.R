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
  lines <- sub("^[[:space:]]+", "", lines, perl = TRUE)
  keyword <- sub("[[:space:]].*$", "", lines, perl = TRUE)
  keyword[startsWith(keyword, "#")] <- "#"
  rest <- sub("^[^[:space:]]*[[:space:]]*", "", lines, perl = TRUE)
  rest <- sub("[[:space:]]*#.*$", "", rest, perl = TRUE)

  numbers <- function(key, min, max, what) {
    at <- which(keyword == key)
    if (!length(at)) return(matrix(numeric(), max, 0))
    f <- strsplit(rest[at], "[[:space:]]+", perl = TRUE)
    n <- lengths(f)
    bad <- which(n < min)
    if (length(bad)) {
      obj_error(label, at[bad[1]], sprintf("'%s' needs at least %d numbers (%s)", key, min, what))
    }
    values <- suppressWarnings(as.numeric(unlist(lapply(f, `[`, seq_len(max)))))
    values <- matrix(values, nrow = max)
    for (row in seq_len(min)) {
      bad <- which(is.na(values[row, ]))
      if (length(bad)) obj_error(label, at[bad[1]], sprintf("'%s' has a value that is not a number", key))
    }
    values
  }
  v <- numbers("v", 3, 4, "x y z [w]")
  # "v x y z r g b" (a common extension) has colours, not w, after xyz.
  nfields <- lengths(strsplit(rest[keyword == "v"], "[[:space:]]+", perl = TRUE))
  w <- ifelse(nfields == 4L & !is.na(v[4, ]), v[4, ], 1)
  vt <- numbers("vt", 1, 2, "u [v]")
  if (ncol(vt)) vt[2, is.na(vt[2, ])] <- 0
  vn <- numbers("vn", 3, 3, "x y z")

  if (!ncol(v)) {
    stop(label, ": has no vertices ('v' lines): is it an OBJ file?", call. = FALSE)
  }
  faces <- which(keyword == "f")
  tokens <- strsplit(rest[faces], "[[:space:]]+", perl = TRUE)
  corners <- lengths(tokens)
  short <- which(corners < 3L)
  if (length(short)) {
    warning(sprintf("%s: %d faces with fewer than 3 corners ignored (first on line %d)",
                    label, length(short), faces[short[1]]), call. = FALSE)
    faces <- faces[-short]
    tokens <- tokens[-short]
    corners <- corners[-short]
  }
  tok <- unlist(tokens, use.names = FALSE)
  line_of <- rep(faces, corners)
  # What follows the first and the second "/": "" when there is none.
  rest_vt <- sub("^[^/]*(/|$)", "", tok, perl = TRUE)
  rest_vn <- sub("^[^/]*(/|$)", "", rest_vt, perl = TRUE)
  # Negative indices count back from the last one defined before the face.
  defined <- function(key) cumsum(keyword == key)[line_of]
  resolve <- function(text, key, total, optional) {
    text <- sub("/.*$", "", text, perl = TRUE)
    empty <- !nzchar(text)
    if (!optional && any(empty)) obj_error(label, line_of[which(empty)[1]], "a face corner has no vertex index")
    idx <- suppressWarnings(as.integer(text))
    bad <- which(!empty & (is.na(idx) | idx == 0L))
    if (length(bad)) {
      obj_error(label, line_of[bad[1]], sprintf("\"%s\" is not a valid index", tok[bad[1]]))
    }
    neg <- which(!empty & idx < 0L)
    if (length(neg)) idx[neg] <- defined(key)[neg] + idx[neg] + 1L
    out <- which(!empty & (idx < 1L | idx > total))
    if (length(out)) {
      obj_error(label, line_of[out[1]], sprintf("\"%s\" refers to %s %d, but there are %d", tok[out[1]],
                                                c(v = "vertex", vt = "texture coordinate",
                                                  vn = "normal")[[key]], idx[out[1]], total))
    }
    idx
  }
  vi <- resolve(tok, "v", ncol(v), FALSE)
  ti <- resolve(rest_vt, "vt", ncol(vt), TRUE)
  ni <- resolve(rest_vn, "vn", ncol(vn), TRUE)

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

  ignored <- setdiff(unique(keyword), c("v", "vn", "vt", "f", "", "#"))
  if (length(ignored)) {
    shown <- paste0('"', utils::head(ignored, 10), '"', collapse = ", ")
    if (length(ignored) > 10) shown <- sprintf("%s and %d more", shown, length(ignored) - 10)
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
  ply <- tryCatch(vtk_call(rglvtk_read_ply, bytes),
                  error = function(e) stop(label, ": ", conditionMessage(e), call. = FALSE))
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

obj_error <- function(label, line, what) {
  stop(sprintf("%s: line %d: %s", label, line, what), call. = FALSE)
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

stl_count <- function(bytes) {
  n <- readBin(bytes[81:84], "integer", size = 4, endian = "little")
  if (n < 0) n + 2^32 else n
}

stl_is_ascii <- function(bytes) {
  starts_solid <- length(bytes) >= 5 && identical(rawToChar(bytes[1:5]), "solid")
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
  text <- tryCatch(rawToChar(bytes), error = function(e) {
    stop(label, ": holds binary data, not an ASCII STL (use ascii = FALSE)", call. = FALSE)
  })
  lines <- sub("^[[:space:]]+", "", strsplit(text, "\r?\n", perl = TRUE)[[1]], perl = TRUE)
  first <- which(nzchar(lines))[1]
  if (is.na(first) || !grepl("^solid", lines[first])) {
    stop(label, ": an ASCII STL file starts with \"solid\"; this one does not", call. = FALSE)
  }
  keyword <- sub("[[:space:]].*$", "", lines)
  facet <- cumsum(keyword == "facet")
  at <- which(keyword == "vertex")
  nfacets <- max(0L, facet)
  per <- tabulate(facet[at], nbins = nfacets)
  bad <- which(per != 3L)
  if (length(bad) || any(facet[at] == 0L)) {
    which_facet <- if (length(bad)) bad[1] else 0L
    stop(sprintf("%s: facet %d has %d vertices, not 3 (truncated or malformed file)", label,
                 which_facet, if (length(bad)) per[bad[1]] else 0L), call. = FALSE)
  }
  fields <- strsplit(sub("^vertex[[:space:]]*", "", lines[at]), "[[:space:]]+")
  values <- suppressWarnings(as.numeric(unlist(lapply(fields, `[`, 1:3))))
  bad <- which(is.na(matrix(values, nrow = 3)), arr.ind = TRUE)
  if (length(bad)) {
    stop(sprintf("%s: line %d: a vertex needs 3 numbers", label, at[bad[1, 2]]), call. = FALSE)
  }
  matrix(values, ncol = 3, byrow = TRUE)
}
