#' Convert an object to triangles
#'
#' `as.triangles3d()` gives the corners of an object's triangles as an
#' n x 3 matrix, three rows a triangle, as [triangles3d()] takes them. A
#' mesh's quads are split in two (corners 1, 2, 3 of every quad, then 1, 3,
#' 4 of every quad, as rgl does); points and segments are left out.
#' `attribute` picks what is listed at each corner: the `"vertices"`, the
#' `"normals"` (n x 3), the `"texcoords"` (n x 2) or the `"colors"` (an n x
#' 4 matrix of red, green, blue in 0..255 and alpha in 0..1). An attribute
#' the object lacks gives `NULL`.
#'
#' The `rglId` method reads back what the shapes with those ids draw (as
#' [as.mesh3d()] of ids does): triangles, quads, surfaces and the other
#' planes become triangles (a surface's cells cut along the diagonal
#' rgl cuts them along); other shapes are left out, as in rgl. rglvtk's
#' drawn geometry holds no texture coordinates, so `attribute =
#' "texcoords"` gives `NULL` there.
#'
#' @param obj The object: a `mesh3d` object or shape ids.
#' @param attribute What to list at each corner.
#' @param subscene Must be `NA`: the current subscene's shapes are read.
#' @param ... Unused.
#' @return An n x 3 (or 2 or 4) matrix, or `NULL`.
#' @seealso [as.mesh3d()], [as.tmesh3d()]
#' @examples
#' tri <- as.triangles3d(cube3d())
#' dim(tri)   # 6 faces, 2 triangles each, 3 corners each
#' open3d(windowRect = c(0, 0, 256, 256))
#' x <- surface3d(x = 1:10, y = 1:10, z = outer(1:10, 1:10, function(a, b) sin(a + b)),
#'                col = "red")
#' tri <- as.triangles3d(x)
#' clear3d()
#' triangles3d(tri, col = "blue")
#' close3d()
#' @export
as.triangles3d <- function(obj, ...) UseMethod("as.triangles3d")

#' @rdname as.triangles3d
#' @export
as.triangles3d.mesh3d <- function(obj, attribute = c("vertices", "normals", "texcoords", "colors"),
                                  ...) {
  check_mesh(obj, "obj")
  attribute <- check_choice(attribute[1], "attribute",
                            c("vertices", "normals", "texcoords", "colors"))
  corners <- mesh_triangle_corners(obj)
  if (!length(corners$vertex)) return(NULL)
  at <- corners$vertex
  switch(attribute,
    vertices = t(mesh_xyz(obj)[, at, drop = FALSE]),
    normals = if (!is.null(obj$normals)) {
      nrm <- obj$normals
      if (nrow(nrm) == 4L) nrm <- rbind(nrm[1, ] / nrm[4, ], nrm[2, ] / nrm[4, ], nrm[3, ] / nrm[4, ])
      t(nrm[1:3, at, drop = FALSE])
    },
    texcoords = if (!is.null(obj$texcoords)) t(obj$texcoords[, at, drop = FALSE]),
    colors = if (!is.null(obj$material$color)) {
      # Which colour each corner takes, by how the mesh's colours apply.
      pick <- switch(if (is.null(obj$meshColor)) "vertices" else obj$meshColor,
                     faces = corners$face, legacy = corners$corner, at)
      n <- max(pick)
      rgb <- t(grDevices::col2rgb(rep_len(obj$material$color, n)))
      alpha <- rep_len(if (is.null(obj$material$alpha)) 1 else obj$material$alpha, n)
      out <- cbind(rgb, alpha = alpha)[pick, , drop = FALSE]
      rownames(out) <- NULL
      out
    })
}

#' @rdname as.triangles3d
#' @export
as.triangles3d.rglId <- function(obj, attribute = c("vertices", "normals", "texcoords", "colors"),
                                 subscene = NA, ...) {
  attribute <- check_choice(attribute[1], "attribute",
                            c("vertices", "normals", "texcoords", "colors"))
  if (!identical(subscene, NA)) stop_arg("subscene", "must be NA (the current subscene)")
  ensure_device3d()
  shapes <- ids3d()
  if (!is.numeric(obj) || anyNA(obj)) stop_arg("obj", "must be shape ids")
  result <- NULL
  faced <- shapes$id[shapes$type %in% c("triangles", "quads", "surface", "planes")]
  for (id in as.integer(obj[obj %in% faced])) {
    g <- vtk_call(rglvtk_shape_geometry, id)
    if (is.null(g) || !nrow(g$positions) || g$per < 3L) next
    n <- nrow(g$positions)
    order <- if (is.null(g$indices)) seq_len(n) else g$indices + 1L
    if (g$per == 4L) {
      q <- matrix(order, nrow = 4)
      order <- if (shapes$type[shapes$id == id] == "surface") surface_triangles(q) else {
        as.vector(rbind(q[1:3, , drop = FALSE], q[c(1, 3, 4), , drop = FALSE]))
      }
    }
    values <- switch(attribute,
      vertices = g$positions,
      normals = g$normals,
      texcoords = NULL,
      colors = {
        rgba <- if (is.null(g$rgba)) matrix(round(g$color * 255), 4, n) else matrix(g$rgba, nrow = 4)
        cbind(red = rgba[1, ], green = rgba[2, ], blue = rgba[3, ], alpha = rgba[4, ] / 255)
      })
    if (is.null(values)) next
    result <- rbind(result, values[order, , drop = FALSE])
  }
  if (!is.null(result) && attribute != "colors") dimnames(result) <- NULL
  result
}

#' @rdname as.triangles3d
#' @export
as.triangles3d.default <- function(obj, ...) {
  as.triangles3d.rglId(as_shape_ids(obj, "obj"), ...)
}

# A surface's cells (quads of grid vertex numbers, x varying fastest) as rgl
# 1.0.1 cuts them: along the diagonal from the cell's corner (i, j) to
# (i - 1, j + 1), the first triangle of every cell, then the second.
surface_triangles <- function(q) {
  # Turn each quad so that its lowest vertex (i - 1, j - 1) comes first.
  low <- apply(q, 2, which.min)
  turn <- outer(0:3, low - 1L, function(k, s) (k + s) %% 4L + 1L)
  r <- matrix(q[cbind(as.vector(turn), rep(seq_len(ncol(q)), each = 4L))], nrow = 4)
  # Counter-clockwise in the grid when the second corner is the next in x.
  ccw <- r[2, ] == r[1, ] + 1L
  first <- ifelse(rep(ccw, each = 3L), as.vector(r[c(1, 2, 4), , drop = FALSE]),
                  as.vector(r[c(4, 1, 2), , drop = FALSE]))
  second <- as.vector(r[c(4, 2, 3), , drop = FALSE])
  c(first, second)
}

# Shape ids, as rglvtk's drawing functions return them (plain integers or
# class "rglId"), checked to be shapes of the current subscene.
as_shape_ids <- function(x, name) {
  if (!is.numeric(x) || !length(x) || anyNA(x) || any(x != round(x))) {
    stop_arg(name, "must be a mesh3d object or shape ids")
  }
  ensure_device3d()
  unknown <- setdiff(x, ids3d()$id)
  if (length(unknown)) {
    stop_arg(name, sprintf("holds %s, which is not a shape of the current subscene", format(unknown[1])))
  }
  structure(as.integer(x), class = "rglId")
}

# The corners of a mesh's triangles and split quads, in rgl's order: the
# vertex at each corner, the face it belongs to (triangles first, then
# quads: the number meshColor = "faces" colours by) and the corner's place
# among all faces' corners (meshColor = "legacy").
mesh_triangle_corners <- function(mesh) {
  nt <- if (length(mesh$it)) ncol(mesh$it) else 0L
  nq <- if (length(mesh$ib)) ncol(mesh$ib) else 0L
  vertex <- integer()
  face <- integer()
  corner <- integer()
  if (nt) {
    vertex <- as.integer(mesh$it)
    face <- rep(seq_len(nt), each = 3L)
    corner <- seq_len(3L * nt)
  }
  if (nq) {
    ib <- matrix(as.integer(mesh$ib), nrow = 4)
    quad_corner <- matrix(3L * nt + seq_len(4L * nq), nrow = 4)
    vertex <- c(vertex, as.vector(ib[1:3, ]), as.vector(ib[c(1, 3, 4), ]))
    face <- c(face, rep(nt + seq_len(nq), each = 3L), rep(nt + seq_len(nq), each = 3L))
    corner <- c(corner, as.vector(quad_corner[1:3, ]), as.vector(quad_corner[c(1, 3, 4), ]))
  }
  list(vertex = vertex, face = face, corner = corner)
}

#' Convert an object to a mesh of triangles
#'
#' `as.tmesh3d()` splits every quad of a mesh into two triangles (corners 1,
#' 2, 3 and 1, 3, 4, appended after the mesh's own triangles), so that the
#' result has no quads; `drop = TRUE` also drops its points and segments.
#' Colours given per face (`meshColor = "faces"`) or per corner
#' (`"legacy"`) follow the faces they belonged to. The default method makes
#' a mesh with [as.mesh3d()] first.
#'
#' @param x An object that [as.mesh3d()] can convert, or a `mesh3d` object.
#' @param drop Whether to drop the points and segments.
#' @param ... Passed to [as.mesh3d()] by the default method; unused by the
#'   `mesh3d` method.
#' @return A `mesh3d` object without quads.
#' @seealso [as.triangles3d()]
#' @examples
#' x <- cuboctahedron3d()
#' x              # quads and triangles
#' as.tmesh3d(x)  # only triangles
#' @export
as.tmesh3d <- function(x, ...) UseMethod("as.tmesh3d")

#' @rdname as.tmesh3d
#' @export
as.tmesh3d.default <- function(x, drop = FALSE, ...) {
  check_flag(drop, "drop")
  as.tmesh3d.mesh3d(as.mesh3d(x, ...), drop = drop)
}

#' @rdname as.tmesh3d
#' @export
as.tmesh3d.mesh3d <- function(x, drop = FALSE, ...) {
  check_mesh(x)
  check_flag(drop, "drop")
  nt <- if (length(x$it)) ncol(x$it) else 0L
  nq <- if (length(x$ib)) ncol(x$ib) else 0L
  if (nq) {
    halves <- matrix(x$ib, nrow = 4)[c(1, 2, 3, 1, 3, 4), , drop = FALSE]
    x$it <- cbind(if (nt) x$it else NULL, matrix(halves, nrow = 3))
    mode <- if (is.null(x$meshColor)) "vertices" else x$meshColor
    material <- x$material
    for (prop in c("color", "alpha")) {
      v <- material[[prop]]
      if (length(v) <= 1L) next
      if (mode == "faces") {
        v <- rep_len(v, nt + nq)
        material[[prop]] <- c(v[seq_len(nt)], rep(v[nt + seq_len(nq)], each = 2L))
      } else if (mode == "legacy") {
        v <- rep_len(v, 3L * nt + 4L * nq)
        quad <- matrix(v[3L * nt + seq_len(4L * nq)], nrow = 4)
        material[[prop]] <- c(v[seq_len(3L * nt)], as.vector(quad[c(1, 2, 3, 1, 3, 4), ]))
      }
    }
    x$material <- material
    x$ib <- NULL
  }
  if (drop) x$ip <- x$is <- NULL
  x
}
