#' Contour lines and filled contours on a surface
#'
#' `contourLines3d()` draws, on a mesh (or on drawn shapes, by their ids),
#' the lines where a function of the vertices takes the values `levels`;
#' `filledContour3d()` colours the bands between consecutive levels. The
#' function is taken as linear across each triangle (quads are split), so
#' the lines are straight within a triangle; `minVertices` subdivides the
#' mesh first (as [subdivision3d()] without deforming it) for a closer
#' approximation of a curved function.
#'
#' `fn` is as for [clipMesh3d()]: a function of `x, y, z` (or of an n x 3
#' matrix), the name of one (`"x"`, `"y"`, `"z"` are the coordinates), the
#' values at the vertices, or `NULL` for the mesh's `values`. For
#' `contourLines3d()` it may also be several names or a (named) list of
#' such functions, each contoured at its own levels. Without `levels`, each
#' function's levels are `pretty(range(values), nlevels)`.
#'
#' A surface with contour lines drawn on it should have `polygon_offset = 1`
#' (see [material3d()]), so that the lines are not hidden in it.
#'
#' @param obj A `mesh3d` object or shape ids (their faces are read back as a
#'   mesh by [as.mesh3d()]).
#' @param fn The function(s) to contour.
#' @param nlevels The number of levels wanted, for [pretty()].
#' @param levels The levels.
#' @param minVertices Subdivide to at least this many vertices first.
#' @param plot Whether to draw the result (`TRUE`) or return it.
#' @param keepValues Whether the mesh returned with `plot = FALSE` keeps the
#'   values of `fn` at its vertices.
#' @param color.palette A function of `n` giving `n` colours.
#' @param col The colours of the bands, one fewer than the levels.
#' @param replace Whether to remove the shapes `obj` (ids) once the filled
#'   contours are drawn.
#' @param ... For the `mesh3d` methods: material properties for
#'   [segments3d()] (lines) or [shade3d()] (bands); for the `rglId` methods:
#'   arguments of the `mesh3d` method.
#' @return With `plot = TRUE`, the ids of what was drawn. Otherwise
#'   `contourLines3d()` returns a data frame of the ends of the contour
#'   segments (`x`, `y`, `z`, the function `fn` (its name or number) and the
#'   `level`), two rows a segment; `filledContour3d()` a mesh of the bands
#'   coloured by face.
#' @seealso [clipMesh3d()], [persp3d()]
#' @examples
#' z <- 2 * volcano
#' x <- 10 * seq_len(nrow(z))
#' y <- 10 * seq_len(ncol(z))
#' open3d(windowRect = c(0, 0, 256, 256))
#' id <- persp3d(x, y, z, aspect = "iso", axes = FALSE, box = FALSE,
#'               polygon_offset = 1)
#' contourLines3d(id)                 # "z" is the default function
#' lines <- contourLines3d(id, levels = 300, plot = FALSE)
#' range(lines$z)                     # all at 300
#' filledContour3d(id, polygon_offset = 1, nlevels = 10, replace = TRUE)
#' close3d()
#' @export
contourLines3d <- function(obj, ...) UseMethod("contourLines3d")

#' @rdname contourLines3d
#' @export
contourLines3d.rglId <- function(obj, ...) {
  contourLines3d.mesh3d(faces_of_ids(obj), ...)
}

#' @rdname contourLines3d
#' @export
contourLines3d.default <- function(obj, ...) {
  contourLines3d.rglId(as_shape_ids(obj, "obj"), ...)
}

#' @rdname contourLines3d
#' @export
contourLines3d.mesh3d <- function(obj, fn = "z", nlevels = 10, levels = NULL, minVertices = 0,
                                  plot = TRUE, ...) {
  check_mesh(obj, "obj")
  nlevels <- check_count(nlevels, "nlevels", min = 1)
  if (!is.null(levels) && (!is.numeric(levels) || !length(levels) || anyNA(levels))) {
    stop_arg("levels", "must be numbers without NA, or NULL")
  }
  minVertices <- check_number(minVertices, "minVertices", min = 0)
  check_flag(plot, "plot")
  fns <- if (is.character(fn)) {
    stats::setNames(as.list(fn), fn)
  } else if (is.list(fn)) {
    fn
  } else {
    list(fn)
  }
  if (!length(fns)) stop_arg("fn", "must give at least one function")
  fn_names <- if (is.null(names(fns))) seq_along(fns) else names(fns)
  funs <- lapply(fns, function(f) {
    if (is.numeric(f) || is.null(f)) NULL else vertex_function(f, "fn", parent.frame(3))
  })
  mesh <- as.tmesh3d.mesh3d(obj, drop = TRUE)
  if (any(!vapply(funs, is.null, logical(1)))) mesh <- subdivide_to(mesh, minVertices)
  xyz <- t(mesh_xyz(mesh))
  it <- if (length(mesh$it)) matrix(as.integer(mesh$it), nrow = 3) else matrix(integer(), 3, 0)
  pieces <- list()
  for (i in seq_along(fns)) {
    values <- mesh_values(mesh, fns[[i]], funs[[i]], "fn")
    levs <- if (is.null(levels)) pretty(range(values), nlevels) else levels
    for (lev in levs) {
      seg <- level_segments(xyz, it, values, lev)
      if (nrow(seg)) {
        pieces[[length(pieces) + 1L]] <- data.frame(x = seg[, 1], y = seg[, 2], z = seg[, 3],
                                                    fn = fn_names[i], level = lev)
      }
    }
  }
  result <- if (length(pieces)) {
    do.call(rbind, pieces)
  } else {
    data.frame(x = numeric(), y = numeric(), z = numeric(), fn = fn_names[0], level = numeric())
  }
  if (!plot) return(result)
  if (!nrow(result)) return(invisible(structure(integer(), class = "rglId")))
  segments3d(result$x, result$y, result$z, ...)
}

# The segments where `values` (linear on each triangle of `it`) cross
# `lev`: 2 rows of coordinates each, from the edge after the lone corner
# to the edge before it.
level_segments <- function(xyz, it, values, lev) {
  if (!ncol(it)) return(matrix(numeric(), 0, 3))
  above <- matrix(values[it] > lev, nrow = 3)
  count <- colSums(above)
  crossed <- which(count == 1L | count == 2L)
  if (!length(crossed)) return(matrix(numeric(), 0, 3))
  above <- above[, crossed, drop = FALSE]
  # The corner alone on its side of the level.
  lone <- ifelse(count[crossed] == 1L, apply(above, 2, which.max), apply(above, 2, which.min))
  v1 <- it[cbind(lone, crossed)]
  v2 <- it[cbind(lone %% 3L + 1L, crossed)]
  v3 <- it[cbind((lone + 1L) %% 3L + 1L, crossed)]
  at <- function(a, b) {
    p <- (lev - values[b]) / (values[a] - values[b])
    xyz[a, , drop = FALSE] * p + xyz[b, , drop = FALSE] * (1 - p)
  }
  ends <- rbind(at(v1, v2), at(v1, v3))
  k <- length(crossed)
  ends[as.vector(rbind(seq_len(k), k + seq_len(k))), , drop = FALSE]
}

#' @rdname contourLines3d
#' @export
filledContour3d <- function(obj, ...) UseMethod("filledContour3d")

#' @rdname contourLines3d
#' @export
filledContour3d.rglId <- function(obj, plot = TRUE, replace = plot, ...) {
  check_flag(plot, "plot")
  check_flag(replace, "replace")
  result <- filledContour3d.mesh3d(faces_of_ids(obj), plot = plot, ...)
  if (replace) pop3d(id = as.integer(obj))
  result
}

#' @rdname contourLines3d
#' @export
filledContour3d.default <- function(obj, ...) {
  filledContour3d.rglId(as_shape_ids(obj, "obj"), ...)
}

#' @rdname contourLines3d
#' @export
filledContour3d.mesh3d <- function(obj, fn = "z", nlevels = 20, levels = pretty(range(values), nlevels),
                                   color.palette = function(n) grDevices::hcl.colors(n, "YlOrRd", rev = TRUE),
                                   col = color.palette(length(levels) - 1), minVertices = 0,
                                   plot = TRUE, keepValues = FALSE, ...) {
  check_mesh(obj, "obj")
  nlevels <- check_count(nlevels, "nlevels", min = 1)
  minVertices <- check_number(minVertices, "minVertices", min = 0)
  check_flag(plot, "plot")
  check_flag(keepValues, "keepValues")
  if (is.list(fn) || (is.character(fn) && length(fn) != 1L)) {
    stop_arg("fn", "must be one function for filledContour3d()")
  }
  fun <- if (is.numeric(fn) || is.null(fn)) NULL else vertex_function(fn, "fn", parent.frame())
  mesh <- as.tmesh3d.mesh3d(obj, drop = TRUE)
  if (!is.null(fun)) mesh <- subdivide_to(mesh, minVertices)
  values <- mesh_values(mesh, fn, fun, "fn")
  if (!is.numeric(levels) || length(levels) < 2L || anyNA(levels)) {
    stop_arg("levels", "must be at least 2 numbers without NA")
  }
  steps <- diff(levels)
  if (!(all(steps > 0) || all(steps < 0))) {
    stop_arg("levels", "must be increasing or decreasing")
  }
  if (!is.function(color.palette)) stop_arg("color.palette", "must be a function of n")
  col <- colour_strings(col, "col")
  col <- rep_len(col, length(levels) - 1L)
  if (!is.null(dots <- list(...)) && length(dots)) merge_material3d(material3d_defaults(), dots)
  # Cut the mesh (coloured by nothing) into one band per pair of levels.
  mesh$material$color <- NULL
  mesh$material$alpha <- NULL
  mesh$meshColor <- "vertices"
  mesh$values <- values
  bands <- list()
  for (i in seq_along(col)) {
    r <- range(levels[c(i, i + 1L)])
    lower <- clip_to_side(mesh, mesh$values - r[1])
    lower$values <- lower$values + r[1]
    band <- clip_to_side(lower, r[2] - lower$values)
    band$values <- r[2] - band$values
    if (length(band$it)) bands[[length(bands) + 1L]] <- list(mesh = band, col = col[i])
  }
  result <- merge_bands(bands, obj$material)
  if (!keepValues || plot) result$values <- NULL
  if (plot) return(shade3d(result, ...))
  result
}

# One mesh of the bands, each triangle in its band's colour.
merge_bands <- function(bands, material) {
  vb <- matrix(numeric(), 4, 0)
  it <- matrix(integer(), 3, 0)
  colours <- character()
  values <- numeric()
  normals <- NULL
  texcoords <- NULL
  for (b in bands) {
    m <- b$mesh
    it <- cbind(it, m$it + ncol(vb))
    vb <- cbind(vb, m$vb)
    colours <- c(colours, rep(b$col, ncol(m$it)))
    values <- c(values, m$values)
    if (!is.null(m$normals)) normals <- cbind(normals, m$normals)
    if (!is.null(m$texcoords)) texcoords <- cbind(texcoords, m$texcoords)
  }
  material$color <- colours
  material$alpha <- NULL
  out <- structure(list(vb = vb, it = it, material = material, normals = normals,
                        texcoords = texcoords, meshColor = "faces", values = values),
                   class = c("mesh3d", "shape3d"))
  out
}

# The faces of drawn shapes as one mesh (points and segments left out).
faces_of_ids <- function(obj) {
  obj <- as_shape_ids(obj, "obj")
  shapes <- ids3d()
  faced <- shapes$id[shapes$type %in% c("triangles", "quads", "surface", "planes", "polygons")]
  obj <- obj[obj %in% faced]
  if (!length(obj)) stop_arg("obj", "holds no shapes with faces (triangles, quads, surfaces)")
  mesh <- as.mesh3d.rglId(structure(obj, class = "rglId"))
  mesh$ip <- mesh$is <- NULL
  mesh
}
