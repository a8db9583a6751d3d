#' Mesh objects
#'
#' rgl's `mesh3d` objects: plain lists of class `c("mesh3d", "shape3d")`
#' holding the vertices in `vb`, a 4 x n matrix of homogeneous coordinates
#' (x, y, z, w; the point is x/w, y/w, z/w), and the vertex numbers of what
#' is drawn from them: `ip` points, `is` segments (2 rows), `it` triangles (3
#' rows, counter-clockwise seen from the front) and `ib` quads (4 rows);
#' optional `normals` (3 or 4 x n) and `texcoords` (2 x n) per vertex, a
#' `material` list and `meshColor`, which says how the material's colours
#' apply (see [shade3d()]). Meshes made by other packages (Rvcg, Morpho) are
#' the same lists and draw the same way.
#'
#' `mesh3d()` builds one from coordinates (`x, y, z` as
#' [grDevices::xyz.coords()] takes them, or `vertices`, 3 or 4 rows) and the
#' index matrices; `tmesh3d()` and `qmesh3d()` are rgl's older forms for a
#' mesh of triangles or of quads, whose `vertices` may be a vector
#' (`homogeneous` says whether it holds 4 or 3 values a vertex).
#'
#' @param x,y,z Vertex coordinates.
#' @param vertices A 3 or 4 row matrix of vertices (or, for `tmesh3d()` and
#'   `qmesh3d()`, a vector of them); takes precedence over `x, y, z`.
#' @param material A list of material properties for drawing, as
#'   [material3d()] takes them.
#' @param normals Normals per vertex: a row per vertex (anything
#'   `xyz.coords()` takes), a 3 or 4 x n matrix of columns as a mesh holds
#'   them, or one normal `c(x, y, z)`; recycled to the vertices.
#' @param texcoords Texture coordinates per vertex (anything
#'   [grDevices::xy.coords()] takes), recycled to the vertices.
#' @param points,segments,triangles,quads Vertex numbers (1-based) of the
#'   points, segments (2 a column), triangles (3) and quads (4): matrices, or
#'   vectors filled into them column by column.
#' @param indices The triangles (`tmesh3d()`) or quads (`qmesh3d()`).
#' @param homogeneous Whether a vector of `vertices` holds 4 (TRUE) or 3
#'   values a vertex.
#' @param meshColor How colours apply: `"vertices"`, `"edges"`, `"faces"` or
#'   `"legacy"` (see [shade3d()]).
#' @return A `c("mesh3d", "shape3d")` object.
#' @seealso [shade3d()], [cube3d()], [as.mesh3d()], [transform3d()]
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' vertices <- c(-1, -1, 0,  1, -1, 0,  1, 1, 0,  -1, 1, 0)
#' m <- mesh3d(vertices = vertices, quads = 1:4)
#' m
#' wire3d(m)
#' shade3d(tmesh3d(c(-1, -1, 0, 1,  1, -1, 0, 1,  0, 1, 1, 1), 1:3), color = "red")
#' snapshot3d(tempfile(fileext = ".png"))
#' close3d()
#' @export
mesh3d <- function(x, y = NULL, z = NULL, vertices, material = NULL, normals = NULL,
                   texcoords = NULL, points = NULL, segments = NULL, triangles = NULL,
                   quads = NULL, meshColor = c("vertices", "edges", "faces", "legacy")) {
  if (missing(vertices)) {
    if (missing(x)) stop_arg("x", "or 'vertices' must give the mesh's vertices")
    xyz <- check_xyz(x, y, z, recycle = TRUE)
    vb <- if (length(xyz$x)) rbind(xyz$x, xyz$y, xyz$z, 1) else matrix(numeric(), nrow = 4)
  } else {
    vb <- mesh_vertices(vertices, "vertices")
  }
  dimnames(vb) <- NULL
  if (!is.null(material) && !is.list(material)) stop_arg("material", "must be a list or NULL")
  if (missing(meshColor) && !is.null(material$meshColor)) meshColor <- material$meshColor
  material$meshColor <- NULL
  meshColor <- check_mesh_color(meshColor)
  if (is.null(texcoords) && !is.null(material$texcoords)) texcoords <- material$texcoords
  material$texcoords <- NULL
  n <- ncol(vb)
  if (!is.null(normals)) {
    if (is.numeric(normals) && is.matrix(normals) && ncol(normals) %in% 3:4 && nrow(normals) == n) {
      # A row per vertex, as xyz.coords() reads a matrix (rgl).
      nrm <- list(x = normals[, 1], y = normals[, 2], z = normals[, 3])
    } else if (is.numeric(normals) && is.matrix(normals) && nrow(normals) %in% 3:4 &&
               ncol(normals) == n) {
      # A column per vertex, as a mesh holds them.
      nrm <- list(x = normals[1, ], y = normals[2, ], z = normals[3, ])
    } else if (is.numeric(normals) && !is.matrix(normals) && length(normals) %% 3L == 0L) {
      nrm <- split(as.double(normals), rep_len(1:3, length(normals)))
      names(nrm) <- c("x", "y", "z")
    } else {
      nrm <- check_xyz(normals, NULL, NULL, names = rep("normals", 3), recycle = TRUE)
    }
    normals <- rbind(rep_len(nrm$x, n), rep_len(nrm$y, n), rep_len(nrm$z, n))
  }
  if (!is.null(texcoords)) {
    st <- tryCatch(grDevices::xy.coords(texcoords, recycle = TRUE),
                   error = function(e) stop_arg("texcoords", "must be texture coordinates (s, t)"))
    if (!is.numeric(st$x) || !is.numeric(st$y)) stop_arg("texcoords", "must be numeric")
    texcoords <- rbind(rep_len(as.double(st$x), n), rep_len(as.double(st$y), n))
  }
  mesh <- list(vb = vb, material = fix_material_names(material), normals = normals,
               texcoords = texcoords, meshColor = meshColor)
  parts <- list(ip = list(points, 1L, "points"), is = list(segments, 2L, "segments"),
                it = list(triangles, 3L, "triangles"), ib = list(quads, 4L, "quads"))
  for (part in names(parts)) {
    p <- parts[[part]]
    if (!is.null(p[[1]])) mesh[[part]] <- index_matrix(p[[1]], p[[2]], p[[3]], n)
  }
  structure(mesh, class = c("mesh3d", "shape3d"))
}

#' @rdname mesh3d
#' @export
tmesh3d <- function(vertices, indices, homogeneous = TRUE, material = NULL, normals = NULL,
                    texcoords = NULL, meshColor = c("vertices", "edges", "faces", "legacy")) {
  old_mesh3d(vertices, indices, homogeneous, material, normals, texcoords, meshColor,
             "triangles", missing(meshColor))
}

#' @rdname mesh3d
#' @export
qmesh3d <- function(vertices, indices, homogeneous = TRUE, material = NULL, normals = NULL,
                    texcoords = NULL, meshColor = c("vertices", "edges", "faces", "legacy")) {
  old_mesh3d(vertices, indices, homogeneous, material, normals, texcoords, meshColor,
             "quads", missing(meshColor))
}

old_mesh3d <- function(vertices, indices, homogeneous, material, normals, texcoords,
                       meshColor, faces, default_color) {
  check_flag(homogeneous, "homogeneous")
  if (default_color && !is.null(material$meshColor)) meshColor <- material$meshColor
  if (is.null(dim(vertices))) {
    if (!is.numeric(vertices)) stop_arg("vertices", "must be numeric")
    rows <- if (homogeneous) 4L else 3L
    if (length(vertices) %% rows) {
      stop_arg("vertices", sprintf("must hold %d values a vertex, but has %d values", rows,
                                   length(vertices)))
    }
    vertices <- matrix(vertices, nrow = rows)
  }
  if (is.matrix(indices)) colnames(indices) <- NULL
  args <- list(vertices = vertices, material = material, normals = normals,
               texcoords = texcoords, meshColor = meshColor)
  args[[faces]] <- indices
  do.call(mesh3d, args)
}

# rgl's meshColor values, partially matched.
check_mesh_color <- function(meshColor) {
  choices <- c("vertices", "edges", "faces", "legacy")
  if (identical(meshColor, choices)) return("vertices")
  check_choice(meshColor, "meshColor", choices)
}

# A 3 or 4 row matrix (or a vector of 3 values a vertex) as 4 homogeneous rows.
mesh_vertices <- function(v, name) {
  if (!is.numeric(v) && !(is.logical(v) && all(is.na(v)))) stop_arg(name, "must be numeric")
  if (is.matrix(v)) {
    if (!nrow(v) %in% 3:4) {
      stop_arg(name, sprintf("must have 3 or 4 rows (x, y, z[, w]), not %d", nrow(v)))
    }
  } else if (length(v) %% 3L == 0L) {
    v <- matrix(v, nrow = 3)
  } else if (length(v) %% 4L == 0L) {
    v <- matrix(v, nrow = 4)
  } else {
    stop_arg(name, "must hold 3 or 4 values a vertex")
  }
  storage.mode(v) <- "double"
  if (nrow(v) == 3L) rbind(v, 1) else v
}

# Vertex numbers as an integer-valued matrix of `rows` rows, each in 1..n.
index_matrix <- function(x, rows, name, n) {
  if (!is.numeric(x) || anyNA(x)) stop_arg(name, "must be vertex numbers, without NA")
  if (!is.matrix(x)) {
    if (length(x) %% rows) {
      stop_arg(name, sprintf("must hold %d vertex numbers each, but has %d", rows, length(x)))
    }
    x <- matrix(x, nrow = rows)
  } else if (nrow(x) != rows) {
    stop_arg(name, sprintf("must have %d rows, not %d", rows, nrow(x)))
  }
  if (length(x) && (any(x < 1 | x > n) || any(x != round(x)))) {
    stop_arg(name, sprintf("must be whole vertex numbers from 1 to %d", n))
  }
  x
}

# rgl spells some material names two ways: col, color.
fix_material_names <- function(material) {
  if (is.null(material)) return(list())
  nms <- names(material)
  if (length(material) && (is.null(nms) || any(!nzchar(nms)))) {
    stop_arg("material", "must be a list of named material properties")
  }
  if (!is.null(nms)) names(material)[nms == "col"] <- "color"
  material
}

#' @rdname mesh3d
#' @param prefix Text printed first.
#' @export
print.mesh3d <- function(x, prefix = "", ...) {
  counts <- c(if (length(x$ip)) paste(length(x$ip), "points"),
              if (length(x$is)) paste(ncol(x$is), "segments"),
              if (length(x$it)) paste(ncol(x$it), "triangles"),
              if (length(x$ib)) paste(ncol(x$ib), "quads"))
  cat(prefix, " mesh3d object with ", ncol(x$vb), " vertices, ",
      paste(counts, collapse = ", "), ".\n", sep = "")
  invisible(x)
}

#' Convert to a mesh
#'
#' `as.mesh3d()` turns an object into a [mesh3d()] object. The default
#' method takes triangle (or quad, segment, point) vertices in order, as
#' [triangles3d()] takes them -- three rows of a matrix, or `x, y, z`, per
#' triangle -- and by default merges vertices that are equal within
#' `tolerance`, so that the triangles share them (and [addNormals()] can
#' smooth the mesh). A mesh is returned as it is.
#'
#' @param x Coordinates as [grDevices::xyz.coords()] takes them, or a mesh.
#' @param y,z Coordinates.
#' @param type What the vertices make: the first of `"triangles"`,
#'   `"quads"`, `"segments"`, `"points"` whose size divides their number.
#' @param smooth Whether to add normals ([addNormals()]).
#' @param tolerance,notEqual,merge How vertices are merged: see
#'   [mergeVertices()]; `merge = FALSE` keeps them all.
#' @param ... Material properties for the mesh.
#' @param triangles Deprecated: `TRUE` for `type = "triangles"`, `FALSE` for
#'   quads.
#' @return A `mesh3d` object.
#' @examples
#' xyz <- rbind(c(0, 0, 0), c(1, 0, 0), c(0, 1, 0),
#'              c(1, 0, 0), c(1, 1, 0), c(0, 1, 0))
#' m <- as.mesh3d(xyz, color = "red")
#' m$it   # the two triangles share two vertices
#' open3d(windowRect = c(0, 0, 256, 256))
#' shade3d(m)
#' close3d()
#' @export
as.mesh3d <- function(x, ...) UseMethod("as.mesh3d")

#' @rdname as.mesh3d
#' @export
as.mesh3d.mesh3d <- function(x, ...) x

#' @rdname as.mesh3d
#' @param subscene Must be `NA`: the current subscene's shapes are read.
#' @details `as.mesh3d()` of shape ids (as [shade3d()] and the other drawing
#'   functions return them; `as.mesh3d()` alone takes every shape of the
#'   current subscene) reads back what those shapes draw: points, segments
#'   and triangles (quads, surfaces and spheres become triangles), each with
#'   vertices of its own and the colours it is drawn in (per face, with
#'   `meshColor = "faces"`, when each triangle has one colour), as rgl's
#'   `as.mesh3d.rglId()` does; [mergeVertices()] joins them. `type` keeps
#'   only shapes of those kinds (`"points"`, `"lines"`, `"triangles"`,
#'   `"quads"`, `"surface"`, `"spheres"`, ...).
#' @export
as.mesh3d.rglId <- function(x, type = NA, subscene = NA, ...) {
  if (!identical(subscene, NA)) stop_arg("subscene", "must be NA (the current subscene)")
  ensure_device3d()
  shapes <- rgl.scene()$shapes
  if (!is.numeric(x) || anyNA(x)) stop_arg("x", "must be shape ids")
  if (!identical(type, NA)) {
    if (!is.character(type)) stop_arg("type", "must be NA or names of kinds of shapes")
    x <- x[x %in% shapes$id[shapes$kind %in% type]]
  }
  unknown <- setdiff(x, shapes$id)
  if (length(unknown)) stop_arg("x", sprintf("holds %d, which is not a shape of the current subscene", unknown[1]))
  vb <- matrix(numeric(), 4, 0)
  parts <- list(ip = integer(), is = integer(), it = integer())
  colours <- list()
  normals <- list()
  for (id in x) {
    g <- vtk_call(rglvtk_shape_geometry, as.integer(id))
    if (is.null(g) || !nrow(g$positions)) next
    per <- g$per
    n <- nrow(g$positions)
    order <- if (is.null(g$indices)) seq_len(n) else g$indices + 1L
    # Each primitive's corners, in order; a quad's four make two triangles.
    corners <- seq_along(order)
    if (per == 4L) {
      corners <- as.vector(matrix(corners, nrow = 4)[c(1, 2, 3, 1, 3, 4), , drop = FALSE])
      per <- 3L
    }
    rgba <- if (is.null(g$rgba)) {
      matrix(round(g$color * 255), 4, n)
    } else {
      matrix(g$rgba, nrow = 4)
    }
    first <- ncol(vb)
    vb <- cbind(vb, rbind(t(g$positions[order, , drop = FALSE]), 1))
    colours[[length(colours) + 1L]] <- rgba[, order, drop = FALSE]
    normals[[length(normals) + 1L]] <- if (is.null(g$normals)) NULL else t(g$normals[order, , drop = FALSE])
    slot <- c("ip", "is", "it")[per]
    parts[[slot]] <- c(parts[[slot]], first + corners)
  }
  rgba <- do.call(cbind, colours)
  material <- list()
  mesh_color <- "vertices"
  faces <- parts$it
  if (length(rgba) && length(faces) && !length(parts$ip) && !length(parts$is)) {
    # One colour per triangle (all three corners alike): rgl's "faces".
    corners <- matrix(faces, nrow = 3)
    key <- function(k) colSums(rgba[, corners[k, ], drop = FALSE] * c(1, 256, 65536, 16777216))
    if (all(key(1) == key(2) & key(1) == key(3))) {
      rgba <- rgba[, corners[1, ], drop = FALSE]
      mesh_color <- "faces"
    }
  }
  if (length(rgba)) {
    material$color <- grDevices::rgb(rgba[1, ], rgba[2, ], rgba[3, ], maxColorValue = 255)
    material$alpha <- rgba[4, ] / 255
    if (length(unique(material$color)) == 1L) material$color <- material$color[1]
    if (length(unique(material$alpha)) == 1L) material$alpha <- material$alpha[1]
  }
  all_normals <- length(normals) && all(!vapply(normals, is.null, logical(1)))
  mesh3d(vertices = vb, material = material,
         normals = if (all_normals) do.call(cbind, normals),
         points = if (length(parts$ip)) parts$ip,
         segments = if (length(parts$is)) matrix(parts$is, nrow = 2),
         triangles = if (length(parts$it)) matrix(parts$it, nrow = 3),
         meshColor = mesh_color)
}

# Whether `x` looks like shape ids of the current device rather than
# coordinates: whole numbers, all of them shapes on the scene.
looks_like_ids <- function(x, y, z) {
  if (!is.numeric(x) || !is.null(dim(x)) || !is.null(y) || !is.null(z) || !length(x) ||
      anyNA(x) || any(x != round(x)) || rgl.cur() == 0) {
    return(FALSE)
  }
  all(x %in% rgl.scene()$shapes$id)
}

#' @rdname as.mesh3d
#' @export
as.mesh3d.default <- function(x, y = NULL, z = NULL,
                              type = c("triangles", "quads", "segments", "points"),
                              smooth = FALSE, tolerance = sqrt(.Machine$double.eps),
                              notEqual = NULL, merge = TRUE, ..., triangles) {
  if (missing(x)) {
    ensure_device3d()
    return(as.mesh3d.rglId(rgl.scene()$shapes$id, ...))
  }
  if (inherits(x, "rglId") || looks_like_ids(x, y, z)) {
    return(as.mesh3d.rglId(x, type = if (missing(type)) NA else type, ...))
  }
  if (!missing(triangles)) {
    warning("Argument 'triangles' is deprecated; please use 'type' instead.", call. = FALSE)
    if (missing(type)) type <- if (isTRUE(triangles)) "triangles" else "quads"
  }
  kinds <- c("triangles", "quads", "segments", "points")
  if (!is.character(type) || !length(type) || anyNA(type)) {
    stop_arg("type", sprintf("must be among %s", paste0('"', kinds, '"', collapse = ", ")))
  }
  type <- kinds[pmatch(type, kinds, duplicates.ok = FALSE)]
  if (anyNA(type)) stop_arg("type", sprintf("must be among %s", paste0('"', kinds, '"', collapse = ", ")))
  check_flag(smooth, "smooth")
  check_flag(merge, "merge")
  tolerance <- check_number(tolerance, "tolerance", min = 0)
  xyz <- check_xyz(x, y, z)
  n <- length(xyz$x)
  per <- c(triangles = 3L, quads = 4L, segments = 2L, points = 1L)
  fits <- type[n %% per[type] == 0L]
  if (!length(fits)) {
    stop_arg("x", sprintf("has %d vertices, which do not make whole %s", n,
                          paste(type, collapse = " or ")))
  }
  type <- fits[1]
  args <- list(vertices = rbind(xyz$x, xyz$y, xyz$z, 1), material = list(...))
  args[[type]] <- matrix(seq_len(n), nrow = per[[type]])
  mesh <- do.call(mesh3d, args)
  if (merge) mesh <- mergeVertices(mesh, notEqual = notEqual, tolerance = tolerance)
  if (smooth && type != "points") mesh <- addNormals(mesh)
  mesh
}

#' Merge duplicated vertices of a mesh
#'
#' Faces that repeat a vertex instead of sharing it are drawn alike but
#' cannot be smoothed by [addNormals()]. `mergeVertices()` keeps one of each
#' set of vertices that are equal (within `tolerance`, as [all.equal()]
#' compares them) in the chosen `attribute`s, and renumbers the faces. As in
#' rgl, normals that only repeat the faces' own are dropped first.
#'
#' @param mesh A `mesh3d` object.
#' @param notEqual `NULL`, or an n x n logical matrix marking pairs of
#'   vertices never to merge.
#' @param attribute What must be equal: any of `"vertices"`, `"colors"`
#'   (with `meshColor = "vertices"`), `"normals"`, `"texcoords"`.
#' @param tolerance Relative tolerance of the comparison.
#' @return The mesh with its duplicated vertices merged.
#' @examples
#' m <- as.mesh3d(rbind(c(0, 0, 0), c(1, 0, 0), c(0, 1, 0),
#'                      c(1, 0, 0), c(1, 1, 0), c(0, 1, 0)), merge = FALSE)
#' ncol(m$vb)                 # 6
#' ncol(mergeVertices(m)$vb)  # 4
#' @export
mergeVertices <- function(mesh, notEqual = NULL, attribute = "vertices",
                          tolerance = sqrt(.Machine$double.eps)) {
  check_mesh(mesh, "mesh")
  tolerance <- check_number(tolerance, "tolerance", min = 0)
  attribute <- check_attributes(attribute)
  if (repeats_face_normals(mesh, tolerance)) mesh$normals <- NULL
  n <- ncol(mesh$vb)
  if (!is.null(notEqual)) {
    if (!is.logical(notEqual) || !identical(as.integer(dim(notEqual)), c(n, n))) {
      stop_arg("notEqual", sprintf("must be a %d by %d logical matrix", n, n))
    }
    notEqual <- notEqual | t(notEqual)
  }
  if (n < 2L) return(mesh)
  keys <- matrix(numeric(), nrow = n, ncol = 0)
  if ("vertices" %in% attribute) keys <- cbind(keys, t(mesh$vb[1:3, , drop = FALSE]) / mesh$vb[4, ])
  normals <- mesh$normals
  if (!is.null(normals) && "normals" %in% attribute) {
    keys <- cbind(keys, if (nrow(normals) == 4L) t(normals[1:3, , drop = FALSE]) / normals[4, ] else t(normals))
  }
  colors <- NULL
  if ("colors" %in% attribute && identical(mesh$meshColor, "vertices") &&
      !is.null(mesh$material$color)) {
    colors <- rep_len(mesh$material$color, n)
    keys <- cbind(keys, t(grDevices::col2rgb(colors)))
  }
  texcoords <- mesh$texcoords
  if (!is.null(texcoords) && "texcoords" %in% attribute) keys <- cbind(keys, t(texcoords))
  # Sorted, equal keys are neighbours: each run of equal ones becomes the
  # vertex that comes first in the sort (the lowest number, for exact ties).
  o <- do.call(order, unname(as.data.frame(keys)))
  into <- seq_len(n)
  if (is.null(notEqual) && !anyNA(keys)) {
    # all.equal()'s test for each sorted neighbour pair at once: the mean
    # absolute difference, relative to the mean size when that exceeds the
    # tolerance.
    a <- keys[o[-n], , drop = FALSE]
    b <- keys[o[-1L], , drop = FALSE]
    diff <- rowMeans(abs(a - b))
    size <- rowMeans(abs(a))
    same <- ifelse(is.finite(size) & size > tolerance, diff / size, diff) <= tolerance
    run <- cumsum(c(TRUE, !same))
    into[o] <- o[match(run, run)]
    n_loop <- 1L
  } else {
    n_loop <- n
  }
  for (k in seq_len(n_loop)[-1L]) {
    a <- o[k - 1L]
    b <- o[k]
    same <- isTRUE(all.equal(keys[a, ], keys[b, ], tolerance = tolerance, check.attributes = FALSE))
    if (same && !(isTRUE(notEqual[into[a], b]))) {
      if (!is.null(notEqual)) {
        notEqual[into[a], ] <- notEqual[b, ] <- notEqual[into[a], ] | notEqual[b, ]
        notEqual[, into[a]] <- notEqual[, b] <- notEqual[, into[a]] | notEqual[, b]
      }
      into[b] <- into[a]
    }
  }
  keep <- sort(unique(into))
  renumber <- integer(n)
  renumber[keep] <- seq_along(keep)
  new_index <- renumber[into]
  for (part in c("ip", "is", "it", "ib")) {
    if (length(mesh[[part]])) {
      idx <- mesh[[part]]
      mesh[[part]] <- if (is.matrix(idx)) {
        matrix(new_index[idx], nrow = nrow(idx))
      } else {
        new_index[idx]
      }
    }
  }
  mesh$vb <- mesh$vb[, keep, drop = FALSE]
  if (!is.null(mesh$normals)) mesh$normals <- mesh$normals[, keep, drop = FALSE]
  if (!is.null(texcoords)) mesh$texcoords <- texcoords[, keep, drop = FALSE]
  if (!is.null(colors)) mesh$material$color <- colors[keep]
  mesh
}

check_attributes <- function(attribute) {
  choices <- c("vertices", "colors", "normals", "texcoords")
  if (!is.character(attribute) || !length(attribute) || anyNA(attribute)) {
    stop_arg("attribute", sprintf("must be among %s", paste0('"', choices, '"', collapse = ", ")))
  }
  hit <- pmatch(attribute, choices, duplicates.ok = TRUE)
  if (anyNA(hit)) {
    stop_arg("attribute", sprintf("must be among %s, not \"%s\"",
                                  paste0('"', choices, '"', collapse = ", "),
                                  attribute[is.na(hit)][1]))
  }
  choices[hit]
}

check_mesh <- function(x, name = "x") {
  if (!inherits(x, "mesh3d") || !is.list(x)) stop_arg(name, "must be a mesh3d object")
  vb <- x$vb
  if (!is.numeric(vb) || !is.matrix(vb) || !nrow(vb) %in% 3:4) {
    stop_arg(name, "must have vertices 'vb' as a 3 or 4 row numeric matrix")
  }
  invisible(x)
}

# The mesh's vertices as three euclidean rows.
mesh_xyz <- function(mesh) {
  vb <- mesh$vb
  if (nrow(vb) == 3L) return(vb)
  rbind(vb[1, ] / vb[4, ], vb[2, ] / vb[4, ], vb[3, ] / vb[4, ])
}

# Unit normals of the faces of `faces` (rows = corners), from the first
# three corners, counter-clockwise = front; NaN for degenerate faces.
face_normals <- function(v, faces) {
  a <- v[, faces[1, ], drop = FALSE]
  b <- v[, faces[2, ], drop = FALSE]
  c <- v[, faces[3, ], drop = FALSE]
  u <- b - a
  w <- c - a
  n <- rbind(u[2, ] * w[3, ] - u[3, ] * w[2, ], u[3, ] * w[1, ] - u[1, ] * w[3, ],
             u[1, ] * w[2, ] - u[2, ] * w[1, ])
  n / rep(sqrt(colSums(n^2)), each = 3)
}

# Whether every vertex's normal is the normal of each face around it: then
# the normals only say what the faces say, and merging would blur them.
repeats_face_normals <- function(mesh, tolerance) {
  normals <- mesh$normals
  if (is.null(normals) || !length(mesh$it) || length(mesh$ib)) return(FALSE)
  v <- mesh_xyz(mesh)
  nrm <- normals[1:3, , drop = FALSE]
  nrm <- nrm / rep(sqrt(colSums(nrm^2)), each = 3)
  fn <- face_normals(v, mesh$it)
  for (j in 1:3) {
    if (!isTRUE(all.equal(fn, nrm[, mesh$it[j, ], drop = FALSE], tolerance = tolerance,
                          check.attributes = FALSE))) {
      return(FALSE)
    }
  }
  TRUE
}

#' Add normals to a mesh so that it draws smooth
#'
#' Gives each vertex the mean of the normals of the faces around it,
#' weighted by the face's angle at the vertex (`angleWeighted = TRUE`) or
#' equally, so that [shade3d()] shades the mesh smoothly instead of face by
#' face. Faces must share vertices for that to smooth anything: see
#' [mergeVertices()].
#'
#' @param x A `mesh3d` or `shapelist3d` object.
#' @param angleWeighted Weigh each face by its angle at the vertex (`TRUE`)
#'   or all equally (`FALSE`; rgl weighs by area then, which its unnormalised
#'   cross products do; `NA` too).
#' @param ... Passed to the methods.
#' @return The object with `normals` (4 x n, w = 1).
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' y <- subdivision3d(tetrahedron3d(col = "red"), depth = 3)
#' shade3d(y)                                   # faceted
#' shade3d(translate3d(addNormals(y), 1, 0, 0))  # smooth
#' close3d()
#' @export
addNormals <- function(x, ...) UseMethod("addNormals")

#' @rdname addNormals
#' @export
addNormals.mesh3d <- function(x, angleWeighted = TRUE, ...) {
  check_mesh(x)
  check_flag(angleWeighted, "angleWeighted", na_ok = TRUE)
  v <- mesh_xyz(x)
  n <- ncol(v)
  sums <- matrix(0, 3, n)
  for (faces in list(x$it, x$ib)) {
    if (!length(faces)) next
    per <- nrow(faces)
    a <- v[, faces[1, ], drop = FALSE]
    # The face's normal from corners 3, 1, 2 (rgl's choice for quads too).
    u <- a - v[, faces[3, ], drop = FALSE]
    w <- v[, faces[2, ], drop = FALSE] - a
    fn <- rbind(u[2, ] * w[3, ] - u[3, ] * w[2, ], u[3, ] * w[1, ] - u[1, ] * w[3, ],
                u[1, ] * w[2, ] - u[2, ] * w[1, ])
    good <- colSums(is.na(fn)) == 0
    if (isTRUE(angleWeighted)) fn <- fn / rep(sqrt(colSums(fn^2)), each = 3)
    else if (is.na(angleWeighted)) fn <- fn / rep(sqrt(colSums(fn^2)), each = 3)
    for (j in seq_len(per)) {
      weight <- 1
      if (isTRUE(angleWeighted)) {
        prev <- faces[(j + per - 2L) %% per + 1L, ]
        nxt <- faces[j %% per + 1L, ]
        here <- v[, faces[j, ], drop = FALSE]
        p <- v[, prev, drop = FALSE] - here
        q <- v[, nxt, drop = FALSE] - here
        cosine <- colSums(p * q) / sqrt(colSums(p^2) * colSums(q^2))
        weight <- acos(pmin(1, pmax(-1, cosine)))
      }
      contrib <- fn * rep(weight, each = 3)
      contrib[, !good] <- 0
      contrib[is.na(contrib)] <- 0
      sums <- sums + sum_columns(contrib, faces[j, ], n)
    }
  }
  len <- sqrt(colSums(sums^2))
  x$normals <- rbind(sums / rep(len, each = 3), 1)
  x
}

# The columns of `values` summed into `n` columns by their target `to`.
sum_columns <- function(values, to, n) {
  out <- matrix(0, nrow(values), n)
  if (!length(to)) return(out)
  s <- rowsum(t(values), to, reorder = TRUE)
  out[, as.integer(rownames(s))] <- t(s)
  out
}

#' Subdivide a mesh
#'
#' Replaces each triangle and quad of a mesh by four, with new vertices
#' half-way along the edges (and at the centre of each quad), and by default
#' smooths the result by moving each vertex to the mean of its neighbours
#' (the deform step), `depth` times over. `divide.mesh3d()`,
#' `normalize.mesh3d()` and `deform.mesh3d()` are the single steps.
#' Coordinates stay homogeneous: the weights in row 4 grow, and
#' `normalize = TRUE` sets them back to 1 after each division.
#'
#' @param x,mesh A `mesh3d` object.
#' @param depth How many times to subdivide.
#' @param normalize Set w to 1 after dividing.
#' @param deform Smooth after dividing.
#' @param vb,ib,it The vertices and faces to work on.
#' @param ... Unused.
#' @return The subdivided mesh.
#' @examples
#' open3d(windowRect = c(0, 0, 256, 256))
#' shade3d(subdivision3d(cube3d(), depth = 3), color = "red", alpha = 0.5)
#' close3d()
#' @export
subdivision3d <- function(x, ...) UseMethod("subdivision3d")

#' @rdname subdivision3d
#' @export
subdivision3d.mesh3d <- function(x, depth = 1, normalize = FALSE, deform = TRUE, ...) {
  check_mesh(x)
  depth <- check_count(depth, "depth", min = 0, max = 10)
  check_flag(normalize, "normalize")
  check_flag(deform, "deform")
  for (i in seq_len(depth)) {
    x <- divide.mesh3d(x)
    if (normalize) x <- normalize.mesh3d(x)
    if (deform) x <- deform.mesh3d(x)
  }
  x
}

#' @rdname subdivision3d
#' @export
divide.mesh3d <- function(mesh, vb = mesh$vb, ib = mesh$ib, it = mesh$it) {
  vb <- mesh_vertices(vb, "vb")
  nv <- ncol(vb)
  nq <- if (length(ib)) ncol(ib) else 0L
  nt <- if (length(it)) ncol(it) else 0L
  # Every face's corners with the corner before and after; edges are named
  # by their two vertex numbers and numbered in the order the faces meet
  # them (each corner meets the edge to the next corner, then the edge from
  # the previous one), after the vertices and the quads' centres.
  corner_sets <- list()
  if (nq) corner_sets$q <- list(f = ib, per = 4L)
  if (nt) corner_sets$t <- list(f = it, per = 3L)
  # An edge's key: its two vertex numbers in one (exact) double.
  edge_key <- function(a, b) pmin(a, b) * (nv + 1) + pmax(a, b)
  met <- numeric()
  for (cs in corner_sets) {
    f <- cs$f
    per <- cs$per
    this <- as.vector(f)
    nxt <- as.vector(f[c(2:per, 1L), , drop = FALSE])
    prv <- as.vector(f[c(per, 1:(per - 1L)), , drop = FALSE])
    met <- c(met, as.vector(rbind(edge_key(this, nxt), edge_key(prv, this))))
  }
  edges <- unique(met)
  first_edge <- nv + nq
  edge_number <- function(a, b) first_edge + match(edge_key(a, b), edges)
  total <- first_edge + length(edges)
  # Each new vertex is the sum of the homogeneous vertices around it, as
  # often as faces meet it: the weights in w make it the mean.
  contrib_to <- integer()
  contrib_from <- integer()
  out <- list(material = mesh$material)
  if (nq) {
    this <- as.vector(ib)
    nxt <- as.vector(ib[c(2:4, 1L), , drop = FALSE])
    prv <- as.vector(ib[c(4L, 1:3), , drop = FALSE])
    centre <- nv + rep(seq_len(nq), each = 4L)
    en <- edge_number(this, nxt)
    ep <- edge_number(prv, this)
    out$ib <- matrix(rbind(this, en, centre, ep), nrow = 4)
    contrib_to <- c(contrib_to, centre, en, ep)
    contrib_from <- c(contrib_from, this, this, this)
  }
  if (nt) {
    this <- as.vector(it)
    nxt <- as.vector(it[c(2:3, 1L), , drop = FALSE])
    prv <- as.vector(it[c(3L, 1:2), , drop = FALSE])
    en <- edge_number(this, nxt)
    ep <- edge_number(prv, this)
    corners <- matrix(rbind(this, en, ep), nrow = 3)
    # The middle triangle, from the last corner's edge on.
    inner <- matrix(en, nrow = 3)[c(3L, 1L, 2L), , drop = FALSE]
    faces <- array(0L, c(3L, 4L, nt))
    faces[, 1:3, ] <- corners
    faces[, 4, ] <- inner
    out$it <- matrix(faces, nrow = 3)
    contrib_to <- c(contrib_to, en, ep)
    contrib_from <- c(contrib_from, this, this)
  }
  accumulate <- function(values) {
    rows <- nrow(values)
    acc <- matrix(0, rows, total)
    acc[, seq_len(nv)] <- values
    if (length(contrib_to)) {
      s <- rowsum(t(values[, contrib_from, drop = FALSE]), contrib_to, reorder = TRUE)
      at <- as.integer(rownames(s))
      acc[, at] <- acc[, at] + t(s)
    }
    acc
  }
  out$vb <- accumulate(vb)
  counts <- NULL
  if (!is.null(mesh$normals) || !is.null(mesh$texcoords)) {
    counts <- accumulate(matrix(1, 1, nv))[1, ]
  }
  if (!is.null(mesh$normals)) {
    nrm <- mesh$normals
    if (nrow(nrm) == 4L) nrm <- rbind(nrm[1, ] / nrm[4, ], nrm[2, ] / nrm[4, ], nrm[3, ] / nrm[4, ])
    out$normals <- accumulate(nrm) / rep(counts, each = 3)
  }
  if (!is.null(mesh$texcoords)) out$texcoords <- accumulate(mesh$texcoords) / rep(counts, each = 2)
  out$meshColor <- mesh$meshColor
  structure(out, class = c("mesh3d", "shape3d"))
}

#' @rdname subdivision3d
#' @export
normalize.mesh3d <- function(mesh) {
  w <- mesh$vb[4, ]
  mesh$vb <- rbind(mesh$vb[1, ] / w, mesh$vb[2, ] / w, mesh$vb[3, ] / w, 1)
  mesh
}

#' @rdname subdivision3d
#' @export
deform.mesh3d <- function(mesh, vb = mesh$vb, ib = mesh$ib, it = mesh$it) {
  vb <- mesh_vertices(vb, "vb")
  nv <- ncol(vb)
  # Each vertex becomes the sum, over the faces' corners at it, of itself
  # and the corners before and after it.
  to <- integer()
  from <- integer()
  for (f in list(ib, it)) {
    if (!length(f)) next
    per <- nrow(f)
    this <- as.vector(f)
    nxt <- as.vector(f[c(2:per, 1L), , drop = FALSE])
    prv <- as.vector(f[c(per, 1:(per - 1L)), , drop = FALSE])
    to <- c(to, this, this, this)
    from <- c(from, prv, this, nxt)
  }
  if (!length(to)) return(mesh)
  out <- matrix(0, 4, nv)
  s <- rowsum(t(vb[, from, drop = FALSE]), to, reorder = TRUE)
  out[, as.integer(rownames(s))] <- t(s)
  mesh$vb <- out
  mesh
}
